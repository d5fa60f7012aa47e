#pragma once
// One robot of the fleet as the solvers see it (issue 14): where its route starts and ends (as
// oracle ids, so every distance and path is the oracle's exact one), its speed and its battery
// (length) limit. The objective of every solver is the longest route TIME, route length x scale
// / speed; with equal speeds that is the paper's longest length L (§3.2).
//
// Oracle ids of a run: 0 is the depot, 1..goals are the goals to visit (each exactly once by one
// robot), ids above `goals` are robot starts and fixed ends that are not the depot. A route of
// robot r with goals c1..cm is  start -> c1 -> ... -> cm -> end  (an open route stops at cm; a
// route without goals is start -> end, or nothing when open or end == start).
#include <limits>
#include <vector>

#include "polymtsp/paths/oracle.hpp"

namespace polymtsp::solvers {

/// `RobotSpec::end` of a route that ends at its last goal.
inline constexpr int kOpenEnd = -1;

struct RobotSpec {
  int start = 0;     ///< oracle id of the start (0: the depot); never one of the goals 1..goals
  int end = 0;       ///< oracle id of the fixed end (== start: closed tour), or kOpenEnd
  double speed = 1;  ///< world units per second, finite, > 0
  /// Battery limit on the route length, world units (> 0; infinity: none).
  double max_length = std::numeric_limits<double>::infinity();
  bool open() const { return end == kOpenEnd; }
  bool closed() const { return end == start; }
};

/// k robots at the depot with closed tours, speed 1 and no limit: today's (and the paper's) fleet.
std::vector<RobotSpec> uniform_fleet(int k);

/// True when every robot is at the depot, closed, speed 1 and unlimited (solvers may then take
/// their single-depot fast path).
bool is_uniform(const std::vector<RobotSpec>& fleet);

/// Length of robot `r`'s route through `goals` (oracle ids, in order), map units, from the
/// oracle's exact city-city distances. O(goals).
double route_length(const paths::Oracle& oracle, const RobotSpec& r, const std::vector<int>& goals);

/// route_length x scale / speed: the route's time, seconds.
double route_time(const paths::Oracle& oracle, double scale, const RobotSpec& r, const std::vector<int>& goals);

}  // namespace polymtsp::solvers
