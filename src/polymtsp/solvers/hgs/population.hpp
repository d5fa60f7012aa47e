#pragma once
// The population (Vidal et al. 2012 §4): individuals with their pairwise broken-pairs distances,
// parent selection by binary tournament on the biased fitness (cost rank + diversity rank), and
// survivor selection that cuts the population back to mu, clones first, then the worst biased
// fitness.
#include <random>
#include <vector>

#include "polymtsp/solvers/hgs/individual.hpp"
#include "polymtsp/solvers/hgs/params.hpp"

namespace polymtsp::solvers::hgs {

class Population {
 public:
  Population(const HgsParams& params, double eps) : params_(params), eps_(eps) {}

  /// Adds an individual; at mu + lambda members, survivor selection cuts back to mu.
  void add(Individual ind);
  /// A parent: the better biased fitness of two members drawn at random. Requires size() >= 1.
  const Individual& select(std::mt19937_64& rng);
  void clear();
  int size() const { return static_cast<int>(members_.size()); }

  /// Biased fitness of every member (lower is better): rank by cost / (size - 1) +
  /// (1 - elite / size) x rank by diversity contribution / (size - 1).
  std::vector<double> biased_fitness() const;

 private:
  double diversity(size_t i) const;  ///< mean distance to the `close` nearest other members
  void remove(size_t i);
  void survivors();
  const HgsParams& params_;
  double eps_;
  std::vector<Individual> members_;
  std::vector<std::vector<double>> dist_;
};

}  // namespace polymtsp::solvers::hgs
