#include "polymtsp/solvers/hgs/split.hpp"

#include <algorithm>
#include <limits>

namespace polymtsp::solvers::hgs {

void Split::prepare(const std::vector<int>& tour) {
  tour_ = &tour;
  const size_t n = tour.size();
  prefix_.assign(n, 0.0);
  for (size_t i = 1; i < n; ++i) prefix_[i] = prefix_[i - 1] + ins_.d(tour[i - 1], tour[i]);
}

double Split::segment_cost(int r, int i, int j) const {
  const std::vector<int>& t = *tour_;
  if (i >= j) return ins_.cost(r, ins_.d(ins_.start(r), ins_.end(r)));
  const double len = ins_.d(ins_.start(r), t[static_cast<size_t>(i)]) + prefix_[static_cast<size_t>(j - 1)] -
                     prefix_[static_cast<size_t>(i)] + ins_.d(t[static_cast<size_t>(j - 1)], ins_.end(r));
  return ins_.cost(r, len);
}

std::vector<std::vector<int>> Split::split(const std::vector<int>& tour) {
  prepare(tour);
  const int n = static_cast<int>(tour.size()), k = ins_.robots();
  constexpr double inf = std::numeric_limits<double>::infinity();
  prev_.assign(static_cast<size_t>(n) + 1, inf);
  prev_[0] = 0;
  cur_.assign(static_cast<size_t>(n) + 1, inf);
  for (int r = 0; r < k; ++r) {
    for (int j = 0; j <= n; ++j) {
      // Smallest i in [0, j] with prev_[i] >= f_r(i, j); the optimum is there or just before.
      int lo = 0, hi = j;
      while (lo < hi) {
        const int mid = (lo + hi) / 2;
        if (prev_[static_cast<size_t>(mid)] >= segment_cost(r, mid, j))
          hi = mid;
        else
          lo = mid + 1;
      }
      double best = std::max(prev_[static_cast<size_t>(lo)], segment_cost(r, lo, j));
      if (lo > 0) best = std::min(best, std::max(prev_[static_cast<size_t>(lo - 1)], segment_cost(r, lo - 1, j)));
      cur_[static_cast<size_t>(j)] = best;
    }
    std::swap(prev_, cur_);
  }
  bound_ = prev_[static_cast<size_t>(n)];

  // Greedy at T*: each robot goes as far as its cost stays within the bound.
  const double limit = bound_ + std::max(ins_.eps(), 1e-12 * bound_);
  std::vector<std::vector<int>> routes(static_cast<size_t>(k));
  int i = 0;
  for (int r = 0; r < k; ++r) {
    int j = i;
    if (r == k - 1)
      j = n;  // whatever rounding left over goes to the last robot
    else
      while (j < n && segment_cost(r, i, j + 1) <= limit) ++j;
    routes[static_cast<size_t>(r)].assign(tour.begin() + i, tour.begin() + j);
    i = j;
  }
  return routes;
}

}  // namespace polymtsp::solvers::hgs
