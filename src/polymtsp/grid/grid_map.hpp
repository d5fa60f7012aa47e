#pragma once
// A ROS map_server map (YAML + PGM/PNG image) as a polygon with holes: the whole pipeline.
//   YAML (map_yaml) -> image (image_reader) -> cells (occupancy_grid) -> free space (free_space)
//   -> pixel-edge rings (grid_tracer) -> inward simplification (ring_simplifier) -> metres.
#include <optional>
#include <string>
#include <vector>

#include "polymtsp/geometry/domain.hpp"
#include "polymtsp/grid/free_space.hpp"
#include "polymtsp/grid/lattice.hpp"
#include "polymtsp/grid/map_yaml.hpp"
#include "polymtsp/grid/occupancy_grid.hpp"

namespace polymtsp::grid {

struct GridOptions {
  bool unknown_free = false;                ///< unknown cells are free (default: obstacles)
  std::optional<double> simplify;           ///< tolerance in metres, >= 0 (0: no simplification); default one pixel
  std::optional<double> min_obstacle_area;  ///< m^2, >= 0: smaller obstacle specks are removed; default 4 pixels' area
  std::optional<geometry::Point> depot;     ///< metres, map frame: keep its free component (default: the largest)
  /// True when any option differs from its default (they apply to map_server maps only).
  bool any_set() const { return unknown_free || simplify || min_obstacle_area || depot; }
};

/// Default simplification tolerance, in pixels.
inline constexpr double kDefaultSimplifyPixels = 1.0;
/// Default smallest obstacle kept, in pixels.
inline constexpr long long kDefaultMinObstaclePixels = 4;

/// What the import did, for `info`. Areas in m^2.
struct GridReport {
  int width = 0, height = 0;          ///< pixels
  double resolution = 0;              ///< metres per pixel
  long long pixels = 0;               ///< width x height
  long long free_pixels = 0;          ///< free in the grid (unknown ones too with unknown_free)
  long long region_pixels = 0;        ///< pixels the polygon stands for: its component + removed specks
  int free_components = 0;            ///< 4-connected free components in the grid
  long long dropped_free_pixels = 0;  ///< free pixels of the other components
  int specks_removed = 0;             ///< obstacle specks below min_obstacle_area made free
  int pinches = 0;                    ///< diagonal wall contacts split (grid_tracer)
  int vertices_traced = 0;            ///< polygon vertices before simplification
  int vertices = 0;                   ///< after simplification
  double simplify = 0;                ///< tolerance used, metres
  double region_area = 0;             ///< region_pixels x resolution^2
  double polygon_area = 0;            ///< free area of the polygon
};

struct GridMap {
  MapYaml yaml;
  OccupancyGrid grid;
  FreeSpace free;
  std::vector<LRing> rings;           ///< simplified, quarter pixels (lattice.hpp); [0] is the border
  geometry::Ring border;              ///< metres, map frame, counter-clockwise
  std::vector<geometry::Ring> holes;  ///< metres, map frame, clockwise
  GridReport report;
  std::vector<std::string> warnings;
  /// The image file's bytes as read (import_grid_map), so a map's SHA-256 can cover the image
  /// too; empty for polygon_from_grid.
  std::string image_bytes;
};

/// Map frame (metres) of a lattice point (quarter pixels): origin + R(yaw) (resolution x pixel).
geometry::Point to_map_frame(const OccupancyGrid& g, double qx, double qy);
/// The pixel (column, row from the top) holding a map-frame point; may be outside the grid.
std::pair<int, int> pixel_of(const OccupancyGrid& g, geometry::Point p);

/// Imports a map_server map from its YAML text; `source` is the YAML file's name (messages; the
/// image is found relative to its folder). Throws InputError naming the file and field for bad
/// YAML, image, option, or a map without free space.
GridMap import_grid_map(const std::string& yaml_text, const std::string& source, const GridOptions& opt);

/// The steps after reading, for a grid in memory (tests).
GridMap polygon_from_grid(OccupancyGrid grid, const GridOptions& opt);

}  // namespace polymtsp::grid
