#include "polymtsp/grid/grid_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/grid/grid_tracer.hpp"
#include "polymtsp/grid/image.hpp"
#include "polymtsp/grid/ring_simplifier.hpp"

namespace polymtsp::grid {

geometry::Point to_map_frame(const OccupancyGrid& g, double qx, double qy) {
  const double u = qx / kQuarter * g.resolution, v = qy / kQuarter * g.resolution;
  if (g.yaw == 0) return {g.origin_x + u, g.origin_y + v};
  const double c = std::cos(g.yaw), s = std::sin(g.yaw);
  return {g.origin_x + c * u - s * v, g.origin_y + s * u + c * v};
}

std::pair<int, int> pixel_of(const OccupancyGrid& g, geometry::Point p) {
  const double dx = p.x - g.origin_x, dy = p.y - g.origin_y;
  const double c = std::cos(g.yaw), s = std::sin(g.yaw);
  const double u = (g.yaw == 0 ? dx : c * dx + s * dy) / g.resolution;
  const double v = (g.yaw == 0 ? dy : -s * dx + c * dy) / g.resolution;
  const double col = std::floor(u), from_bottom = std::floor(v);
  auto clampi = [](double x) { return static_cast<int>(std::clamp(x, -1.0, double(kMaxImageSide) + 1)); };
  return {clampi(col), clampi(g.height - 1 - from_bottom)};
}

namespace {

long long min_obstacle_pixels(const OccupancyGrid& g, const GridOptions& opt) {
  if (!opt.min_obstacle_area) return kDefaultMinObstaclePixels;
  const double a = *opt.min_obstacle_area;
  if (!(std::isfinite(a) && a >= 0)) throw InputError(fmt::format("min_obstacle_area must be a finite number >= 0, got {}", a));
  const double px = a / (g.resolution * g.resolution);
  const double near = std::round(px);
  // n pixels are below the area when n < px; an area of a whole number of pixels, up to rounding, is that number.
  return static_cast<long long>(std::min(std::abs(px - near) <= 1e-9 * std::max(1.0, px) ? near : std::ceil(px), 1e18));
}

double tolerance_metres(const OccupancyGrid& g, const GridOptions& opt) {
  if (!opt.simplify) return kDefaultSimplifyPixels * g.resolution;
  const double t = *opt.simplify;
  if (!(std::isfinite(t) && t >= 0)) throw InputError(fmt::format("simplify must be a finite number >= 0, got {}", t));
  return t;
}

geometry::Ring to_metres(const OccupancyGrid& g, const LRing& r) {
  geometry::Ring out;
  out.reserve(r.size());
  for (const LPoint& p : r) out.push_back(to_map_frame(g, double(p.x), double(p.y)));
  return out;
}

}  // namespace

GridMap polygon_from_grid(OccupancyGrid grid, const GridOptions& opt) {
  GridMap m;
  FreeSpaceOptions fo;
  fo.unknown_free = opt.unknown_free;
  fo.min_obstacle_pixels = min_obstacle_pixels(grid, opt);
  const double tol = tolerance_metres(grid, opt);
  if (opt.depot) fo.seed = pixel_of(grid, *opt.depot);
  m.free = select_free_space(grid, fo);
  TracedRings t = trace_free_space(m.free);
  m.rings.push_back(std::move(t.outer));
  for (auto& h : t.holes) m.rings.push_back(std::move(h));
  simplify_rings(m.rings, tol / grid.resolution * kQuarter);
  GridReport& r = m.report;
  r.width = grid.width;
  r.height = grid.height;
  r.resolution = grid.resolution;
  r.pixels = static_cast<long long>(grid.width) * grid.height;
  r.free_pixels = m.free.free_pixels;
  r.region_pixels = m.free.pixels;
  r.free_components = m.free.free_components;
  r.dropped_free_pixels = m.free.dropped_free_pixels;
  r.specks_removed = m.free.specks_removed;
  r.pinches = t.pinches;
  r.vertices_traced = t.vertices;
  r.simplify = tol;
  const double px_area = grid.resolution * grid.resolution;
  r.region_area = double(r.region_pixels) * px_area;
  std::int64_t twice = 0;
  for (const auto& ring : m.rings) {
    r.vertices += static_cast<int>(ring.size());
    twice += twice_area(ring);
  }
  r.polygon_area = double(twice) / (2.0 * kQuarter * kQuarter) * px_area;
  m.border = to_metres(grid, m.rings[0]);
  for (size_t i = 1; i < m.rings.size(); ++i) m.holes.push_back(to_metres(grid, m.rings[i]));
  m.grid = std::move(grid);
  return m;
}

GridMap import_grid_map(const std::string& yaml_text, const std::string& source, const GridOptions& opt) {
  MapYaml y = parse_map_yaml(yaml_text, source);
  GridMap m;
  try {  // the image's messages name it; the YAML's name leads, as it is the file the user gave
    std::string bytes = read_image_bytes(y.image_path);
    m = polygon_from_grid(classify_image(decode_image(bytes, y.image_path), y), opt);
    m.image_bytes = std::move(bytes);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", source, e.what()));
  }
  m.warnings = y.warnings;
  m.yaml = std::move(y);
  return m;
}

}  // namespace polymtsp::grid
