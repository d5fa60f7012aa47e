#pragma once
// The fleet as a user states it (issue 14, docs/FLEET.md): per robot an optional name, a start
// point (default: the depot), an end (back at the start, open = at its last goal, or a point), a
// battery limit on its route length and a speed. Coordinates are the input's own map units (as
// --depot X,Y); lengths world units; speeds world units per second.
//
// A Fleet is checked when made (fleet_from_json, fleet_from_lists, check_fleet); whether its
// points lie in the free space is the Problem's check (ProblemOptions::fleet), which turns the
// points into oracle ids (solvers::RobotSpec).
#include <limits>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "polymtsp/geometry/point.hpp"

namespace polymtsp::problem {

using geometry::Point;

enum class EndKind {
  Start,  ///< a closed tour: back at its start (the default)
  Open,   ///< the route ends at its last goal (a robot without goals stays at its start)
  Point,  ///< the route ends at `Robot::end_point`
};

/// Limits on speeds (world units per second): every speed in [kMinSpeed, kMaxSpeed], and the
/// fastest at most kMaxSpeedRatio times the slowest, so route times stay finite and the solvers'
/// tolerances (relative to the fastest robot's times) stay above the rounding of the slowest's.
inline constexpr double kMinSpeed = 1e-9;
inline constexpr double kMaxSpeed = 1e9;
inline constexpr double kMaxSpeedRatio = 1e3;

struct Robot {
  std::string name;            ///< optional; plan.json `robot` is the name, else the robot's 0-based index
  std::optional<Point> start;  ///< map units, the input's own coordinates; none: the depot
  EndKind end = EndKind::Start;
  Point end_point{};  ///< for EndKind::Point, map units, the input's own coordinates
  /// Battery limit on the route length, world units, > 0; infinity: none.
  double max_length = std::numeric_limits<double>::infinity();
  double speed = 1;  ///< world units per second, finite, > 0
  /// How messages name this robot's start and end points ("fleet.json: robots[2].start",
  /// "--starts point 3"); filled by the parsers, "robots[i].start" / ".end" when empty.
  std::string start_label, end_label;
};

struct Fleet {
  std::vector<Robot> robots;  ///< >= 1 robot
};

/// Checks every field (finite coordinates, speed in [kMinSpeed, kMaxSpeed] and within
/// kMaxSpeedRatio of each other, max_length > 0, names unique).
/// Throws InputError "WHERE: robots[2].speed must be a positive finite number, got -1", WHERE =
/// `source` (omitted when empty).
void check_fleet(const Fleet& fleet, const std::string& source);

/// Parses a fleet file (docs/FLEET.md): {"robots": [{"name": "a", "start": [x, y], "end":
/// "start" | "open" | [x, y], "max_length": L, "speed": v}, ...]}, every robot field optional,
/// unknown fields refused. Throws InputError "SOURCE: robots[1].end must be \"start\", \"open\"
/// or [x, y], got \"back\"" naming the first bad field.
Fleet fleet_from_json(const std::string& json_text, const std::string& source);
/// The same for a document already parsed (a suite's or a run line's "fleet" value).
Fleet fleet_from_document(const nlohmann::json& fleet, const std::string& source);

/// The short per-fleet-wide form of the command line, each list optional.
struct FleetLists {
  std::optional<std::string> starts;  ///< "x,y;x,y;..." map units, one point per robot
  std::optional<std::string> ends;    ///< "start", "open" (all robots) or "x,y;..." (one point per robot)
  std::optional<double> max_length;   ///< world units, > 0, every robot
  std::optional<std::string> speeds;  ///< "v;v;..." world units per second, one per robot
  std::optional<int> robots;          ///< k; robots beyond the starts' points start at the depot
  std::string prefix;                 ///< put before the field names in messages ("--" for the CLI)
};

/// True when any list is given (then a fleet is made).
bool any_set(const FleetLists& lists);

/// The fleet the lists state: k = `robots`, else the number of points of `starts` (or of `ends`,
/// or of `speeds`); `robots` may exceed the starts' points (the rest start at the depot) but not
/// fall short of them; `ends` points and `speeds` must number k. Messages name the list as
/// prefix + field ("--starts point 2: bad x 'a'", "--speeds must have 3 values (one per robot),
/// got 2").
Fleet fleet_from_lists(const FleetLists& lists);

}  // namespace polymtsp::problem
