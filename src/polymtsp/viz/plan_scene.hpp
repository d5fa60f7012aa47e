#pragma once
// The picture of a plan (paper Fig. 7 style), one home for `solve --png/--svg`, `--frames` and
// bench-report: the free space, the cities, the depot, each robot's path with its length and city
// count, its goals in visit order (for --labels), and L, CE, CQ in the legend.
#include <string>

#include "polymtsp/problem/problem.hpp"
#include "polymtsp/problem/solution.hpp"
#include "polymtsp/viz/render.hpp"

namespace polymtsp::viz {

/// The map, its cities and its depot. The scene refers to `pr`'s domain: keep `pr` alive while
/// drawing it.
Scene problem_scene(const problem::Problem& pr);

/// problem_scene plus the plan's tours, their goals in visit order and the L / CE / CQ legend.
Scene plan_scene(const problem::Problem& pr, const problem::Solution& s, const std::string& title);

}  // namespace polymtsp::viz
