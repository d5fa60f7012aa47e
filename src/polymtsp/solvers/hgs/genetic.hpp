#pragma once
// The HGS main loop (Vidal et al. 2012 §4; Vidal 2022 Algorithm 1): an initial population of
// educated individuals (the first from the nearest-neighbour tour, the others from randomised
// nearest-neighbour tours), then
// per iteration two parents by tournament, order crossover, Split, local search (education),
// insertion and survivor selection; a restart (new population, best kept) after `restart_after`
// iterations without a better best solution. After each educated individual, ceil(kick_rate x n)
// steps of iterated local search on the best individual.
#include <optional>
#include <random>

#include "polymtsp/solvers/hgs/individual.hpp"
#include "polymtsp/solvers/hgs/local_search.hpp"
#include "polymtsp/solvers/hgs/population.hpp"
#include "polymtsp/solvers/hgs/split.hpp"
#include "polymtsp/solvers/registry.hpp"

namespace polymtsp::solvers::hgs {

class Genetic {
 public:
  Genetic(const Instance& ins, const HgsParams& params, uint64_t seed, const StopCondition& stop, const Observer& observer);

  /// Runs until `iterations` offspring or the time limit; the best individual found (there is
  /// always one: the first education is returned even when the clock stops it).
  /// `seed` (routes per robot, every goal once), when given, is educated first and joins the
  /// initial population, so the result is never worse than it.
  Individual run(SolveStatus& status, int& iterations, const std::vector<std::vector<int>>* seed = nullptr);

  /// Every new best individual that is within the battery limits (the seed, the initial
  /// population's, the offspring's), on the run's clock.
  const Trace& trace() const { return trace_; }

  /// Split and local search of a giant tour (education). Sets stopped_ when the clock expired.
  Individual educate(const std::vector<int>& tour);
  /// Local search from given routes.
  Individual educate_routes(std::vector<std::vector<int>> routes);

 private:
  std::vector<int> nearest_neighbour_tour(double noise);
  bool initial_population();
  void consider(const Individual& ind);
  void kick_best();
  void double_bridge(Routes& s);

  const Instance& ins_;
  const HgsParams& params_;
  const StopCondition& stop_;
  const Observer& observer_;
  std::mt19937_64 rng_;
  Split split_;
  LocalSearch ls_;
  Population population_;
  std::optional<Individual> best_;
  Trace trace_;
  int since_best_ = 0;
  bool stopped_ = false;
};

}  // namespace polymtsp::solvers::hgs
