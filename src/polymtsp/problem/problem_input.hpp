#pragma once
// What a Problem is built from, whatever it was read from: io::problem_input converts a map or
// instance file, Problem::from_polygon / from_points fill it from memory. Also the one home of
// "the map's free space at robot radius r" (validate -> inflate -> components), which Problem,
// the command line (info, render, sense) and the bench runner's sensing all use.
#include <string>
#include <vector>

#include "polymtsp/geometry/domain.hpp"
#include "polymtsp/geometry/metric.hpp"
#include "polymtsp/geometry/point.hpp"

namespace polymtsp::problem {

/// World units per map unit accepted everywhere (map files, --scale, plans, Python): [1e-9, 1e9],
/// from nanometres to a million kilometres per map unit. Beyond that, world lengths of a map near
/// the coordinate limit (1e15) overflow to infinity (a plan then records null lengths) or
/// underflow, and pictures cannot draw a scale bar.
inline constexpr double kMinScale = 1e-9;
inline constexpr double kMaxScale = 1e9;
inline bool acceptable_scale(double scale) { return scale >= kMinScale && scale <= kMaxScale; }
/// The rule as messages state it, after the field's name: "must be in [1e-09, 1e+09] (world
/// units per map unit), got 0".
std::string scale_rule(double scale);

using geometry::Point;

/// Raw, unvalidated content of a problem (Problem validates it). Coordinates are in the local
/// frame of geometry::to_local_frame: input coordinate = stored coordinate + origin.
struct ProblemInput {
  std::string name;                   ///< instance name (plan.json "problem"); empty: the stem of `source`
  std::string source;                 ///< file name prefixed to messages ("FILE: no cities"); empty for an
                                      ///< in-memory input, whose messages name its fields ("holes[1]", "cities[5]")
  std::string sha256;                 ///< SHA-256 (hex) of the file's bytes (plan.json map_sha256); empty when
                                      ///< not read from a file (parsed text, in memory)
  bool has_map = false;               ///< false: a Euclidean instance (border and holes unused)
  Point origin{};                     ///< input coordinates = stored coordinates + origin (map units)
  geometry::Ring border;              ///< outer boundary of the map (map units), any orientation
  std::vector<geometry::Ring> holes;  ///< obstacles, in input order
  std::vector<Point> cities;          ///< goal points in input order (map units)
  double scale = 1.0;                 ///< world units per map unit (> 0)
  std::string world_unit;             ///< name of the world unit ("m"); empty: unnamed (plan.json "unit")
  double robot_radius = 0;            ///< default robot radius (world units, >= 0) when ProblemOptions has none
  /// City-city distance without a map: TSPLIB EDGE_WEIGHT_TYPE, else real Euclidean.
  geometry::Metric metric = geometry::Metric::Euclidean;
};

/// How messages name input city i: "city 5" for a file, "cities[5]" for an in-memory input.
std::string city_name(const ProblemInput& in, size_t i);

/// The map of `in` validated into a Domain (geometry::Domain's checks). Domain's messages name
/// rings "border" and "obstacle i" (1-based); here they are prefixed with the file name ("FILE:
/// invalid map: border intersects itself") or, for an in-memory input, name the field ("invalid
/// map: holes[0] intersects itself", 0-based like the vector). Requires in.has_map.
geometry::Domain map_domain(const ProblemInput& in);

/// The free space W of a map for a disc robot.
struct FreeSpace {
  geometry::Domain map;                      ///< the map itself, validated, not inflated (map units)
  std::vector<geometry::Domain> components;  ///< W at the robot radius: its connected components, largest area first (>= 1)
};

/// map_domain(in), then geometry::Domain::inflated by robot_radius (world units, finite, >= 0;
/// divided by in.scale for map units). Throws InputError for an invalid map, a bad radius or
/// no free space left. Requires in.has_map (std::invalid_argument otherwise: a caller's bug).
/// Cost: the GEOS validity check and buffer, O(v log v).
FreeSpace free_space(const ProblemInput& in, double robot_radius);

}  // namespace polymtsp::problem
