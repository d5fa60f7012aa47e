#pragma once
// plan.json, documented field by field in docs/PLAN_FORMAT.md (JSON Schema: schema/plan.schema.json).
// Version 1 (no format_version field): solver, seed, robots, scale, depot, max_length (L),
// total_length (CE), cq, time_s, lower_bound, tours [{cities (0-based input positions), length,
// path}]. Version 2 adds format, format_version, polymtsp_version, map_file, map_sha256,
// robot_radius, world_unit and per tour goals (coordinates in visit order) and path_goal (which
// path points are goals). Coordinates in map units, lengths in world units.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "polymtsp/problem/solution.hpp"

namespace polymtsp::problem {

/// The value of plan.json's "format" field, and the version plan_to_json writes. A reader
/// accepts every version up to this one; the version goes up when a field changes meaning or a
/// required field is added (docs/PLAN_FORMAT.md, "Versions").
inline constexpr const char* kPlanFormat = "polymtsp-plan";
inline constexpr int kPlanFormatVersion = 3;
/// The version written for plans of the paper's fleet (no fleet fields).
inline constexpr int kPlanFormatVersionPlain = 2;

/// Name of the world unit when the map does not say (lengths are then "world units").
inline constexpr const char* kDefaultWorldUnit = "unit";

struct PlanMeta {
  std::string solver;
  uint64_t seed = 0;
  int robots = 0;
  double time_s = -1;      ///< < 0: written as null (reproducible plans)
  double lower_bound = 0;  ///< world units
  int iterations = 0;      ///< epochs / iterations
  std::string status;      ///< solver status name
};

nlohmann::json plan_to_json(const Problem& pr, const Solution& s, const PlanMeta& meta);

/// One tour of a plan as read back from plan.json.
struct PlanTour {
  std::vector<int> cities;     ///< 0-based positions in the input's city list, visiting order
  double length = 0;           ///< world units
  std::vector<Point> path;     ///< map units
  std::vector<Point> goals;    ///< version 2: the cities' coordinates (map units), parallel to `cities`; empty in version 1
  std::vector<int> path_goal;  ///< version 2: per path point, its position in `goals`, or -1; empty in version 1
  // Version 3 (defaults for older versions: the tour's index, the depot, closed, speed 1):
  int robot = 0;                       ///< the tour's robot, 0-based (its position in `tours`)
  std::string robot_name;              ///< its name ("robot" was a string), else ""
  Point start{};                       ///< map units; older versions: the depot
  std::optional<Point> end;            ///< map units; none: an open route (ends at its last goal)
  double time = 0;                     ///< seconds; older versions: length (speed 1)
  double speed = 1;                    ///< world units per second
  std::optional<double> length_limit;  ///< the robot's max_length, world units; none: no limit
};

/// A plan read back from plan.json: what pictures and waypoint exports need.
struct PlanFile {
  std::string source;  ///< where it was read from (messages)
  int format_version = 1;
  std::string solver;
  int robots = 0;
  Point depot{};          ///< map units
  double max_length = 0;  ///< L, world units
  double max_time = 0;    ///< the longest route time, seconds; older versions: max_length
  bool feasible = true;   ///< version 3: false when a route is over its length_limit
  double scale = 1;       ///< world units per map unit (version 1 plans without "scale": 1)
  std::vector<PlanTour> tours;
  // Version 2 (defaults for version 1):
  std::optional<std::string> map_file;    ///< file name of the map or instance the plan was made for
  std::optional<std::string> map_sha256;  ///< its SHA-256 (64 lowercase hex digits); none: not recorded
  double robot_radius = 0;                ///< world units
  std::string world_unit = kDefaultWorldUnit;
  // Recorded by every writer, read when present (checked: every city but the depot's is in
  // exactly one tour, and total_length is the sum of the tour lengths):
  int cities = -1;                      ///< input cities of the problem; -1: not recorded
  std::optional<int> depot_input_city;  ///< the input city that is the depot, if one is
};

/// Reads plan.json strictly: valid JSON, an object holding solver (string), robots (integer
/// >= 1), depot ([x, y]), max_length (finite >= 0) and tours (an array of `robots` objects, each
/// with cities (array of integers >= 0), length (finite >= 0) and path (non-empty array of
/// [x, y])); coordinates finite. A plan with format_version (1 or 2; absent means 1) must have
/// format "polymtsp-plan"; version 2 also needs the version-2 fields of docs/PLAN_FORMAT.md, with
/// goals parallel to cities and path_goal parallel to path, each goal at its path point exactly,
/// once, in visiting order. Version 3 also needs max_time, feasible and per tour robot (name
/// or index), start, end (or null), time, speed and length_limit (or null); each path starts
/// at its start and, unless open, ends at its end. Other fields are ignored (newer writers may add some). Throws
/// InputError "SOURCE: FIELD must be ..., got ..." naming the first bad field, e.g.
/// "tours[0].path[3]".
PlanFile plan_from_json(const std::string& json_text, const std::string& source);
/// The same for a plan already parsed (e.g. the one plan_to_json just built).
PlanFile plan_from_json(const nlohmann::json& plan, const std::string& source);

/// Why `plan` cannot have been made for the map file whose SHA-256 is `map_sha256`: a
/// description ("made for MAP_FILE (SHA-256 0123456789ab...)") when the plan records another
/// hash; nothing when the hashes agree or the plan records none (version 1 plans).
std::optional<std::string> plan_map_mismatch(const PlanFile& plan, const std::string& map_sha256);

}  // namespace polymtsp::problem
