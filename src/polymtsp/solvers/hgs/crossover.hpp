#pragma once
// Order crossover OX (Oliver, Smith & Holland 1987; Prins 2004 §3.2) on giant tours.
#include <random>
#include <vector>

namespace polymtsp::solvers::hgs {

/// A child of two giant tours of the same goals (ids 1..n, n = a.size()): a's positions i..j
/// (drawn at random, cyclic) are copied in place, the other positions get the remaining goals
/// in b's order, starting after j. O(n).
std::vector<int> order_crossover(const std::vector<int>& a, const std::vector<int>& b, std::mt19937_64& rng);

}  // namespace polymtsp::solvers::hgs
