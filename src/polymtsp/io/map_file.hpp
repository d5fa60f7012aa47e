#pragma once
// Raw content of an input file (map and/or cities), before validation into a Domain/Problem.
// Coordinates are held in a local frame: file coordinate = stored coordinate + origin (see
// to_local_frame). Everything downstream computes in that frame; outputs in the file's own
// coordinates (plan.json, written problems, messages) add `origin` back. io::problem_input
// (load_problem.hpp) turns a MapFile into a problem::ProblemInput.
#include <optional>
#include <string>
#include <vector>

#include "polymtsp/geometry/domain.hpp"
#include "polymtsp/geometry/metric.hpp"
#include "polymtsp/grid/grid_map.hpp"

namespace polymtsp::io {

enum class FileFormat {
  MapPoints,     ///< Faigl's [INFO]/[MAP_POINTS]/[MAP_BORDER]/[MAP_OBSTACLE]/[CITY_POINTS]
  Simple,        ///< [SCALE]/[BORDER]/[OBSTACLE]/[CITIES]
  MtspInstance,  ///< "name EUC_2D m" then "id x y"; node 1 is the depot
  Tsplib,        ///< TSPLIB TYPE TSP, NODE_COORD_SECTION, EDGE_WEIGHT_TYPE EUC_2D, CEIL_2D or ATT
  Wkt,           ///< WKT POLYGON, or GEOMETRYCOLLECTION of a POLYGON and POINT/MULTIPOINT cities
  RosGrid,       ///< ROS map_server YAML + PGM/PNG occupancy grid (grid::import_grid_map), metres in the map frame
};

const char* format_name(FileFormat f);

struct MapFile {
  FileFormat format = FileFormat::Simple;
  std::string source;  ///< file name used in messages
  /// SHA-256 (hex) of the file's bytes (read_map_file; empty for parsed text). A ROS map (also
  /// YAML text given to parse_map_text) has the hash of the YAML's bytes followed by its image
  /// file's bytes, so an edited image is another map.
  std::string sha256;
  std::string name;  ///< instance name where the format has one
  /// Name of the world unit: "m" for ROS maps, [INFO] UNITS=... of a map file, else "" (unnamed).
  std::string world_unit;
  double scale = 1.0;                   ///< world units per map unit
  bool has_map = false;                 ///< false for Euclidean instances
  geometry::Point origin{};             ///< file coordinates = stored coordinates + origin (to_local_frame)
  geometry::Ring border;                ///< raw border ring (unvalidated), relative to origin
  std::vector<geometry::Ring> holes;    ///< raw holes in file order
  std::vector<geometry::Point> cities;  ///< in file order, relative to origin
  int salesmen = 0;                     ///< m from an mTSP instance header, else 0
  double robot_radius = 0;              ///< ROBOT_RADIUS from [INFO] (world units), default for solve
  std::vector<std::string> warnings;    ///< e.g. skipped unknown sections
  /// City-city distance without a map: TSPLIB EDGE_WEIGHT_TYPE, else real Euclidean.
  geometry::Metric metric = geometry::Metric::Euclidean;
  std::optional<grid::GridReport> grid;  ///< what the grid import did (RosGrid only)
  std::string image_file;                ///< RosGrid: the image file read with the YAML (its resolved path)
};

/// Reads and parses any supported format (detected from the content). Throws InputError with
/// "FILE:LINE: reason" for unreadable, empty, binary, truncated or malformed input.
/// A `.yaml`/`.yml` file, or content with an `image:` line, is a ROS map_server map, read with
/// `grid` (see read_grid_map); `grid` is not used for other formats.
MapFile read_map_file(const std::string& path, const grid::GridOptions& grid = {});

/// Parses text already in memory; `source` names it in messages. `force` skips format detection
/// (fuzzing one reader at a time).
MapFile parse_map_text(const std::string& text, const std::string& source, const FileFormat* force = nullptr,
                       const grid::GridOptions& grid = {});

/// A map_server map as a MapFile: the polygon of grid::import_grid_map (border, holes, in metres
/// in the ROS map frame, moved to the local frame), scale 1, no cities, the import's report.
MapFile read_grid_map(const std::string& yaml_text, const std::string& source, const grid::GridOptions& grid);
/// The MapFile of an imported grid (the second half of read_grid_map).
MapFile grid_map_file(const grid::GridMap& g, const std::string& source);

/// Moves the coordinates of `m` (border, holes, cities; origin must be (0, 0)) to their local
/// frame (geometry::to_local_frame), once, when every point is read (parse_map_text calls it),
/// and sets m.origin. Throws InputError naming m.source when the coordinates span more than
/// geometry::kMaxSpan or are too coarse for the map (geometry::local_frame_origin).
void to_local_frame(MapFile& m);

/// Reads a separate city list: lines of "x y" or "id x y", optionally under a [CITIES] header.
std::vector<geometry::Point> read_cities_file(const std::string& path);

/// Whole file (regular file or pipe) as a string; throws InputError if missing, unreadable, a
/// directory, device or socket, or above max_bytes.
std::string read_text_file(const std::string& path, size_t max_bytes = size_t{1} << 30);

}  // namespace polymtsp::io
