#pragma once
// Pictures of maps, partitions, cities and plans. One drawing routine, two cairo surfaces
// (SVG and PNG), so both files always show the same thing.
#include <optional>
#include <string>
#include <vector>

#include "polymtsp/geometry/domain.hpp"
#include "polymtsp/grid/grid_map.hpp"
#include "polymtsp/mesh/convex_partition.hpp"

struct _cairo_surface;  // cairo_surface_t, without pulling cairo.h into every user

namespace polymtsp::viz {

struct Scene {
  const geometry::Domain* domain = nullptr;          ///< may be null (Euclidean instance)
  const mesh::ConvexPartition* partition = nullptr;  ///< draws diagonals dashed when set
  std::vector<geometry::Point> cities;               ///< map units
  std::optional<geometry::Point> depot;              ///< map units
  std::vector<std::vector<geometry::Point>> tours;   ///< closed polylines, one per robot
  std::vector<std::string> tour_labels;              ///< legend entries, one per tour
  std::vector<std::string> legend;                   ///< extra legend lines (L, CE, CQ, ...)
  std::string title;
  std::vector<std::vector<geometry::Point>> nodes;  ///< optional SOM rings (drawn thin)
  std::vector<geometry::Point> marks;               ///< optional red dots (e.g. uncovered points), map units
  std::vector<double> coverage_radii;               ///< optional: circle per city (map units)
  /// Optional, parallel to coverage_radii: what each city sees (convex pieces, map units, e.g.
  /// sensing::visible_regions); drawn clipped to its disc instead of the whole disc.
  std::vector<std::vector<std::vector<geometry::Point>>> coverage_regions;
  /// Goals of each tour in visit order (map units), parallel to tours; numbered 1, 2, ... next
  /// to each goal when `labels` is set.
  std::vector<std::vector<geometry::Point>> tour_goals;
  bool labels = false;
  /// Optional, parallel to tours (issue 14): each robot's start (a triangle) and fixed end (a
  /// diamond; none: a closed tour or an open route) in its colour, map units. Empty: every robot
  /// starts and ends at the depot.
  std::vector<geometry::Point> robot_starts;
  std::vector<std::optional<geometry::Point>> robot_ends;
  int arrows_per_tour = 3;  ///< direction arrows along each tour, evenly spaced by length (0..100)
  /// World units per map unit for the scale bar; 0: the domain's scale (1 without a domain).
  double world_per_unit = 0;
  std::string unit = "units";  ///< world unit the scale bar names ("m" for ROS maps)
  /// Optional occupancy grid drawn in grey under the polygon: scene coordinate = map frame
  /// (metres) - grid_offset (the local frame's origin, io::MapFile::origin).
  const grid::GridMap* grid = nullptr;
  geometry::Point grid_offset{};
};

/// A round length for the scale bar: 1, 2 or 5 x 10^k world units.
struct ScaleBar {
  double world_length = 0;  ///< world units
  std::string label;        ///< e.g. "5 m", "0.2 units"
  double px = 0;            ///< its length in the picture, pixels
};

/// Where a scene lands in its picture (the same for SVG and PNG).
struct Layout {
  double x0 = 0, y0 = 0;   ///< map point drawn at the lower-left corner of the drawing area
  double px_per_unit = 1;  ///< picture pixels per map unit
  double width_px = 0, height_px = 0, margin = 0, legend_w = 0;
  ScaleBar bar;
  geometry::Point to_px(geometry::Point p) const {
    return {margin + (p.x - x0) * px_per_unit, height_px - margin - (p.y - y0) * px_per_unit};
  }
};

/// The largest 1/2/5 x 10^k not above `max_world` (> 0), labelled with `unit`.
ScaleBar round_scale_bar(double max_world, const std::string& unit);

/// The layout render_picture uses for this scene and width (100..8000 px, clamped).
Layout picture_layout(const Scene& scene, int width_px = 1000);

enum class ImageFormat { Svg, Png };

/// The scene as the bytes of an SVG or PNG file; width_px is the picture width (100..8000 px).
/// Rendering into memory lets the caller decide where and when the picture is written
/// (io::Outputs). Text that is not valid UTF-8 is drawn with \xNN escapes (cairo refuses it).
std::string render_picture(const Scene& scene, ImageFormat format, int width_px = 1000);

/// Writes the scene to `path` (io::write_output_file: atomic for regular files).
/// Throws InputError when the file cannot be written.
void render_scene(const Scene& scene, const std::string& path, ImageFormat format, int width_px = 1000);

/// Writes a PNG (for image surfaces), finishes and destroys the surface; throws InputError with
/// cairo's reason when anything failed. Shared by every picture writer.
void finish_surface(::_cairo_surface* surf, const std::string& path, ImageFormat format);

/// Colour of robot i (distinct for the first 10, then cycling hues), components in [0,1].
void robot_colour(int i, double& r, double& g, double& b);

}  // namespace polymtsp::viz
