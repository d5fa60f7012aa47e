#pragma once
// Solutions, their indicators (paper §3.2) and the validator every solver's output must pass.
#include <string>
#include <vector>

#include "polymtsp/problem/problem.hpp"

namespace polymtsp::problem {

struct Tour {
  std::vector<int> cities;  ///< goals (oracle ids 1..goal_count()) in visiting order, start and end excluded
  double length = 0;        ///< world units
  double time = 0;          ///< length / the robot's speed, seconds (== length at speed 1)
  /// Polyline in map units (local frame) from the robot's start through its goals to its end
  /// (closed tours: back at the start; open routes: stop at the last goal). A route without
  /// goals is [start, start] when closed, [start] when open, start -> end when the end is fixed.
  std::vector<Point> path;
};

struct Solution {
  std::vector<Tour> tours;      ///< one per robot
  double max_length() const;    ///< L, world units
  double max_time() const;      ///< the objective (issue 14): the longest route time, seconds
  double total_length() const;  ///< CE, world units
  double cq() const;            ///< sample standard deviation / mean of tour lengths (0 for k = 1)
};

/// Tour lengths from the exact city-city distances and paths from the exact shortest paths
/// between consecutive points of each route: robot r's start, its goals tours[r], its end
/// (fleet[r], oracle ids; see Tour::path). Requires fleet.size() == tours.size().
Solution build_solution(const Problem& pr, const std::vector<std::vector<int>>& tours,
                        const std::vector<solvers::RobotSpec>& fleet);
/// The same with pr.robot_specs(tours.size()) (the Problem's fleet, else k robots at the depot).
Solution build_solution(const Problem& pr, const std::vector<std::vector<int>>& tours);

enum class ValidationStatus {
  Valid,
  WrongTourCount,  ///< not exactly k tours
  BadCity,         ///< a city id out of range or the depot inside a tour
  CityVisitedTwice,
  CityMissing,
  PathNotClosed,         ///< path does not start and end at the depot
  PathMissesCity,        ///< path does not pass the tour's cities in order
  PathLeavesFreeSpace,   ///< a path segment is not inside W (the original map's or the inflated one)
  ClearanceBelowRadius,  ///< a path segment comes closer than the robot radius to the original map's boundary
  LengthMismatch,        ///< reported length differs from the path length (1e-9 relative)
  WrongStart,            ///< a route with a fixed or open end does not start at its robot's start
  WrongEnd,              ///< a route with a fixed or open end does not end at its end (open: its last goal)
  TimeMismatch,          ///< reported time differs from length / speed (1e-9 relative)
  /// A route is longer than its robot's max_length (1e-9 relative). Checked last: a solution
  /// with this status is correct in every other respect, only infeasible (the plan is still
  /// written, with "feasible": false).
  OverLengthLimit,
};

struct Validation {
  ValidationStatus status = ValidationStatus::Valid;
  std::string detail;  ///< human-readable, names the tour and city
  bool ok() const { return status == ValidationStatus::Valid; }
};

/// Checks every property the plan promises. Paths are checked twice: against the ORIGINAL map
/// grown by the robot radius r (every segment in W at distance >= r - clearance_tolerance(r) from
/// every original edge; r below the coordinate resolution counts as 0, as in inflation), which
/// does not trust the inflated polygon, and against the inflated free space by segment walks.
/// O(total path length x walk cost + path segments x original edges near them).
/// Route ends: a closed route (end == start) must start and end at its start (PathNotClosed
/// otherwise), others start at the start (WrongStart) and end at the fixed end or, open, at the
/// last goal (WrongEnd); times must equal length / speed (TimeMismatch); lengths at most
/// max_length (OverLengthLimit, checked after everything else). `fleet` as for build_solution.
Validation validate(const Problem& pr, const Solution& s, const std::vector<solvers::RobotSpec>& fleet);
/// The same with pr.robot_specs(k); a tour count other than k is WrongTourCount.
Validation validate(const Problem& pr, const Solution& s, int k);

/// Whether a route of `length` is over the robot's `max_length` (world units). Lengths within
/// 1e-9 (relative) of the limit pass: the solvers compare the same sums, rounded differently.
/// The one rule for validate, over_limit_message, plan.json's "feasible" and its readers.
bool over_length_limit(double length, double max_length);

/// The first route over its robot's max_length, by how much, for the CLI's exit-3 line:
/// "robot 2 route 123.4 m exceeds its max_length 100 m by 23.4 m" (world units named `unit`,
/// omitted when empty), or "" when none is.
std::string over_limit_message(const Problem& pr, const Solution& s, const std::vector<solvers::RobotSpec>& fleet,
                               const std::string& unit);

/// Lower bound on L (world units): max(max_i 2 d(depot, c_i), MST(all cities incl. depot) / k).
/// The k closed tours together form a connected graph spanning all cities, so their total length
/// is at least the minimum spanning tree of the exact distance graph, and L >= CE / k. O(m^2) in a
/// map (Prim); without a map O(m log m) (Delaunay MST), and the radial bound alone beyond 20 000 cities.
double lower_bound(const Problem& pr, int k);

/// Lower bound on the fleet objective, the longest route time T (seconds): the bound above when
/// `fleet` is solvers::is_uniform (there time = length), else the largest of
///  - per goal g, min over robots r of the shortest route through g alone, (d(s_r, g) +
///    d(g, e_r)) x scale / v_r (open: d(s_r, g) x scale / v_r): some robot visits g, and by the
///    triangle inequality its route is at least that long;
///  - per robot with a fixed end, d(s_r, e_r) x scale / v_r (even an empty route goes there);
///  - MST' x scale / sum_r v_r, where MST' is the minimum spanning tree of the goals and one
///    node R standing for all starts and ends, with d'(R, g) = min over starts and fixed ends t
///    of d(t, g) and d'(g, h) = min(d(g, h), d'(R, g) + d'(R, h)). The union of the routes' legs
///    connects every goal to some start, so with the terminals merged into R it contains a
///    spanning tree of that graph, each leg no shorter than its d': sum_r len_r >= MST'. And
///    sum_r len_r = sum_r v_r T_r / scale <= T x sum_r v_r / scale.
/// O(goals^2 + goals x terminals); beyond 20 000 goals without a map only the first two bounds.
double lower_bound(const Problem& pr, const std::vector<solvers::RobotSpec>& fleet);

}  // namespace polymtsp::problem
