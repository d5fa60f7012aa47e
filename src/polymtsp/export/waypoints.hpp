#pragma once
// Waypoints robots can follow, from a plan (docs/PLAN_FORMAT.md, "Waypoint files"): CSV, a nav2
// FollowWaypoints YAML (geometry_msgs/PoseStamped poses per robot) and GeoJSON. Every path point
// of a tour becomes one waypoint: the robot's start first ("start": the depot unless the plan
// has a fleet) and its end last ("end"; an open route's last point is its last goal), the goals
// ("goal") and the bends of the collision-free path between them ("via"). Coordinates are the
// plan's (map units: metres in the ROS map frame for ROS maps); lengths are world units.
#include <optional>
#include <string>
#include <vector>

#include "polymtsp/problem/plan_json.hpp"

namespace polymtsp::exporter {

enum class WaypointFormat { Csv, Nav2Yaml, GeoJson };

/// The format of a waypoint file from its name's extension (case-insensitive): .csv, .yaml or
/// .yml, .geojson; nothing for any other name.
std::optional<WaypointFormat> waypoint_format_of(const std::string& path);
/// The accepted extensions, for messages: ".csv, .yaml, .yml or .geojson".
const char* waypoint_extensions();

enum class WaypointKind { Start, Goal, Via, End };
const char* kind_name(WaypointKind k);  ///< "start", "goal", "via", "end"

struct Waypoint {
  WaypointKind kind = WaypointKind::Via;
  geometry::Point p{};  ///< map units, the plan's frame
  /// Heading in radians, (-pi, pi], counter-clockwise from +x: toward the next path point that
  /// differs from this one; the last point (and any point after which the path does not move
  /// again) keeps the heading it arrived with; 0 for a path that never moves.
  double yaw = 0;
  int order = -1;     ///< goals: position in the tour's visiting order (0-based), else -1
  int city = -1;      ///< goals: 0-based position in the input's city list, else -1
  double length = 0;  ///< path length from the start to here, world units
};

/// The waypoints of every tour (one list per robot, in path order). Throws InputError naming
/// plan.source when the plan has no goal flags (format version 1).
std::vector<std::vector<Waypoint>> plan_waypoints(const problem::PlanFile& plan);

/// The waypoint file's whole content in `format`. Throws as plan_waypoints.
std::string waypoints_text(const problem::PlanFile& plan, WaypointFormat format);

}  // namespace polymtsp::exporter
