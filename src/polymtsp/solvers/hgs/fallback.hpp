#pragma once
// The plan HGS returns when the clock expires before its distance matrix exists (issue 15 item
// 3): no distances are computed; the goals are ordered along a Hilbert space-filling curve over
// their positions (Bartholdi & Platzman 1982: such an order is a tour within O(log n) of the
// optimum, about 25 % above it on uniform points) and the order is cut into one run per robot of
// about equal straight-line length. O(n log n) time, O(n) memory.
#include <cstdint>
#include <vector>

#include "polymtsp/paths/oracle.hpp"

namespace polymtsp::solvers::hgs {

/// Position of (x, y) in [0, 2^16)^2 along the Hilbert curve of order 16.
uint64_t hilbert_index(uint32_t x, uint32_t y);

/// Goals 1..goals (oracle ids) sorted by the Hilbert index of their oracle positions in the goals'
/// bounding square (ties by id).
std::vector<int> hilbert_order(const paths::Oracle& oracle, int goals);

/// Goals 1..goals (oracle ids) in Hilbert-curve order of their oracle positions, cut into
/// `robots` (>= 1) consecutive runs of about equal straight-line length (the first run also
/// counts the way from the depot, id 0). Every goal once; runs may be empty when robots > goals.
std::vector<std::vector<int>> space_filling_runs(const paths::Oracle& oracle, int goals, int robots);

}  // namespace polymtsp::solvers::hgs
