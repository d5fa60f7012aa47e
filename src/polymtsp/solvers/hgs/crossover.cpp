#include "polymtsp/solvers/hgs/crossover.hpp"

#include <algorithm>

namespace polymtsp::solvers::hgs {

std::vector<int> order_crossover(const std::vector<int>& a, const std::vector<int>& b, std::mt19937_64& rng) {
  const size_t n = a.size();
  if (n < 2) return a;
  std::uniform_int_distribution<size_t> pick(0, n - 1);
  const size_t i = pick(rng);
  size_t j = pick(rng);
  while (j == i) j = pick(rng);
  std::vector<int> child(n, 0);
  std::vector<char> used(n + 1, 0);
  // Copy a[i..j] (cyclically).
  for (size_t p = i;; p = (p + 1) % n) {
    child[p] = a[p];
    used[static_cast<size_t>(a[p])] = 1;
    if (p == j) break;
  }
  // Fill from b, starting after j.
  size_t out = (j + 1) % n;
  for (size_t q = 0; q < n; ++q) {
    const int g = b[(j + 1 + q) % n];
    if (used[static_cast<size_t>(g)]) continue;
    child[out] = g;
    out = (out + 1) % n;
  }
  return child;
}

}  // namespace polymtsp::solvers::hgs
