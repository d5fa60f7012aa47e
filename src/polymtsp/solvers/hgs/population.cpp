#include "polymtsp/solvers/hgs/population.hpp"

#include <algorithm>
#include <numeric>

namespace polymtsp::solvers::hgs {

void Population::add(Individual ind) {
  for (size_t i = 0; i < members_.size(); ++i) {
    const double d = broken_pairs(ind, members_[i]);
    dist_[i].push_back(d);
  }
  std::vector<double> row;
  for (size_t i = 0; i < members_.size(); ++i) row.push_back(dist_[i].back());
  row.push_back(0);
  dist_.push_back(std::move(row));
  members_.push_back(std::move(ind));
  if (size() >= params_.population + params_.generation) survivors();
}

void Population::clear() {
  members_.clear();
  dist_.clear();
}

double Population::diversity(size_t i) const {
  std::vector<double> d;
  for (size_t j = 0; j < members_.size(); ++j)
    if (j != i) d.push_back(dist_[i][j]);
  if (d.empty()) return 0;
  const size_t c = std::min(d.size(), static_cast<size_t>(params_.close));
  std::partial_sort(d.begin(), d.begin() + static_cast<long>(c), d.end());
  return std::accumulate(d.begin(), d.begin() + static_cast<long>(c), 0.0) / static_cast<double>(c);
}

std::vector<double> Population::biased_fitness() const {
  const size_t n = members_.size();
  std::vector<double> fit(n, 0);
  if (n <= 1) return fit;
  std::vector<size_t> by_cost(n), by_div(n);
  std::iota(by_cost.begin(), by_cost.end(), 0);
  by_div = by_cost;
  std::stable_sort(by_cost.begin(), by_cost.end(), [&](size_t a, size_t b) { return better(members_[a], members_[b], eps_); });
  std::vector<double> div(n);
  for (size_t i = 0; i < n; ++i) div[i] = diversity(i);
  std::stable_sort(by_div.begin(), by_div.end(), [&](size_t a, size_t b) { return div[a] > div[b]; });
  const double weight = 1.0 - static_cast<double>(params_.elite) / static_cast<double>(n);
  for (size_t r = 0; r < n; ++r) {
    fit[by_cost[r]] += static_cast<double>(r) / static_cast<double>(n - 1);
    fit[by_div[r]] += weight * static_cast<double>(r) / static_cast<double>(n - 1);
  }
  return fit;
}

void Population::remove(size_t i) {
  members_.erase(members_.begin() + static_cast<long>(i));
  dist_.erase(dist_.begin() + static_cast<long>(i));
  for (auto& row : dist_) row.erase(row.begin() + static_cast<long>(i));
}

void Population::survivors() {
  while (size() > params_.population) {
    const std::vector<double> fit = biased_fitness();
    size_t worst = 0;
    bool worst_clone = false;
    for (size_t i = 0; i < members_.size(); ++i) {
      bool clone = false;
      for (size_t j = 0; j < members_.size() && !clone; ++j) clone = j != i && dist_[i][j] == 0;
      // Clones go first (they add nothing), then the worst biased fitness.
      if ((clone && !worst_clone) || (clone == worst_clone && fit[i] > fit[worst])) worst = i, worst_clone = clone;
    }
    remove(worst);
  }
}

const Individual& Population::select(std::mt19937_64& rng) {
  const std::vector<double> fit = biased_fitness();
  std::uniform_int_distribution<size_t> pick(0, members_.size() - 1);
  const size_t a = pick(rng), b = pick(rng);
  return members_[fit[a] <= fit[b] ? a : b];
}

}  // namespace polymtsp::solvers::hgs
