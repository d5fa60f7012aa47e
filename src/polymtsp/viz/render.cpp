#include "polymtsp/viz/render.hpp"

#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/io/output_file.hpp"
#include "polymtsp/text/utf8.hpp"
#include "polymtsp/viz/grid_image.hpp"

namespace polymtsp::viz {

using geometry::Point;

void robot_colour(int i, double& r, double& g, double& b) {
  static const double pal[10][3] = {{0.89, 0.10, 0.11}, {0.22, 0.49, 0.72}, {0.30, 0.69, 0.29}, {0.60, 0.31, 0.64},
                                    {1.00, 0.50, 0.00}, {0.65, 0.34, 0.16}, {0.97, 0.51, 0.75}, {0.10, 0.70, 0.75},
                                    {0.74, 0.74, 0.13}, {0.30, 0.30, 0.30}};
  const double* c = pal[i % 10];
  r = c[0];
  g = c[1];
  b = c[2];
}

namespace {

// cairo's stream callback: appends the bytes to the std::string passed as closure.
cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void ring_path(cairo_t* cr, const Layout& f, const std::vector<Point>& ring, bool close) {
  for (size_t i = 0; i < ring.size(); ++i) {
    const Point q = f.to_px(ring[i]);
    if (i == 0)
      cairo_move_to(cr, q.x, q.y);
    else
      cairo_line_to(cr, q.x, q.y);
  }
  if (close) cairo_close_path(cr);
}

// The occupancy grid in grey under the polygon: image pixel (c, r) covers lattice [c, c+1] x
// [h-r-1, h-r] (row 0 at the top), placed by grid::to_map_frame (origin, resolution, yaw).
void draw_grid(cairo_t* cr, const Scene& sc, const Layout& f) {
  const grid::OccupancyGrid& g = sc.grid->grid;
  const double q = grid::kQuarter;
  auto px = [&](double c, double r) { return f.to_px(grid::to_map_frame(g, c * q, (g.height - r) * q) - sc.grid_offset); };
  const Point a = px(0, 0), b = px(1, 0), c = px(0, 1);
  cairo_matrix_t m;
  cairo_matrix_init(&m, b.x - a.x, b.y - a.y, c.x - a.x, c.y - a.y, a.x, a.y);
  cairo_surface_t* img = grid_grey_surface(g);
  cairo_save(cr);
  cairo_rectangle(cr, 0, 0, f.width_px - f.legend_w, f.height_px);
  cairo_clip(cr);
  cairo_transform(cr, &m);
  cairo_set_source_surface(cr, img, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_paint(cr);
  cairo_restore(cr);
  cairo_surface_destroy(img);
}

// Obstacles (outside border and holes) grey, free space white; over a grid only a light tint so
// the grid's own cells show through.
void draw_domain(cairo_t* cr, const Scene& sc, const Layout& f, double unit) {
  if (sc.grid)
    cairo_set_source_rgba(cr, 0.55, 0.55, 0.58, 0.3);
  else
    cairo_set_source_rgb(cr, 0.55, 0.55, 0.58);
  cairo_rectangle(cr, 0, 0, f.width_px - f.legend_w, f.height_px);
  ring_path(cr, f, sc.domain->border(), true);
  for (const auto& hole : sc.domain->holes()) ring_path(cr, f, hole, true);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_EVEN_ODD);
  cairo_fill(cr);
  cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
  cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
  cairo_set_line_width(cr, 1.2 * unit);
  ring_path(cr, f, sc.domain->border(), true);
  cairo_stroke(cr);
  for (const auto& hole : sc.domain->holes()) {
    ring_path(cr, f, hole, true);
    cairo_stroke(cr);
  }
}

void draw_partition(cairo_t* cr, const mesh::ConvexPartition& P, const Layout& f, double unit) {
  const double dash[] = {4.0 * unit, 3.0 * unit};
  cairo_set_dash(cr, dash, 2, 0);
  cairo_set_source_rgba(cr, 0.2, 0.35, 0.8, 0.7);
  cairo_set_line_width(cr, 0.7 * unit);
  for (int c = 0; c < P.cell_count(); ++c) {
    const auto& cell = P.cell(c);
    const size_t n = cell.vertices.size();
    for (size_t i = 0; i < n; ++i) {
      const int nb = cell.neighbors[i];
      if (nb < c) continue;  // boundary (-1) or drawn from the other side
      const Point a = f.to_px(P.point(cell.vertices[i]));
      const Point b = f.to_px(P.point(cell.vertices[(i + 1) % n]));
      cairo_move_to(cr, a.x, a.y);
      cairo_line_to(cr, b.x, b.y);
    }
  }
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
}

// Per city its range disc, or (with coverage_regions) what it sees: the visible pieces clipped
// to the disc, filled as one non-zero path so overlapping pieces are not shaded twice.
void draw_coverage(cairo_t* cr, const Scene& sc, const Layout& f) {
  for (size_t i = 0; i < sc.coverage_radii.size() && i < sc.cities.size(); ++i) {
    const Point q = f.to_px(sc.cities[i]);
    cairo_set_source_rgba(cr, 0.1, 0.6, 0.2, 0.15);
    if (i >= sc.coverage_regions.size()) {
      cairo_arc(cr, q.x, q.y, sc.coverage_radii[i] * f.px_per_unit, 0, 2 * M_PI);
      cairo_fill(cr);
      continue;
    }
    cairo_save(cr);
    cairo_arc(cr, q.x, q.y, sc.coverage_radii[i] * f.px_per_unit, 0, 2 * M_PI);
    cairo_clip(cr);
    for (const auto& piece : sc.coverage_regions[i]) ring_path(cr, f, piece, true);
    cairo_fill(cr);
    cairo_restore(cr);
  }
}

void draw_rings(cairo_t* cr, const Scene& sc, const Layout& f, double unit) {
  for (size_t t = 0; t < sc.nodes.size(); ++t) {
    double r, g, b;
    robot_colour(static_cast<int>(t), r, g, b);
    cairo_set_source_rgba(cr, r, g, b, 0.5);
    cairo_set_line_width(cr, 0.8 * unit);
    ring_path(cr, f, sc.nodes[t], true);
    cairo_stroke(cr);
    for (const Point& p : sc.nodes[t]) {
      const Point q = f.to_px(p);
      cairo_arc(cr, q.x, q.y, 1.6 * unit, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  }
}

// n filled triangles along the polyline (pixels) at lengths (i + 1/2) / n of its total, each
// pointing along the direction of travel there. One path per arrow.
void draw_arrows(cairo_t* cr, const std::vector<Point>& px, int n, double size) {
  double total = 0;
  for (size_t i = 1; i < px.size(); ++i) total += geometry::distance(px[i - 1], px[i]);
  if (n <= 0 || total <= 0) return;
  size_t seg = 1;
  double before = 0;  // length of the polyline before segment seg
  for (int k = 0; k < n; ++k) {
    const double at = (k + 0.5) / n * total;
    while (seg + 1 < px.size() && before + geometry::distance(px[seg - 1], px[seg]) < at) {
      before += geometry::distance(px[seg - 1], px[seg]);
      ++seg;
    }
    const Point a = px[seg - 1], b = px[seg];
    const double len = geometry::distance(a, b);
    if (len <= 0) continue;
    const Point d{(b.x - a.x) / len, (b.y - a.y) / len}, nrm{-d.y, d.x};
    const double t = std::clamp((at - before) / len, 0.0, 1.0);
    const Point q{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    cairo_move_to(cr, q.x + d.x * size, q.y + d.y * size);
    cairo_line_to(cr, q.x - d.x * size * 0.7 + nrm.x * size * 0.7, q.y - d.y * size * 0.7 + nrm.y * size * 0.7);
    cairo_line_to(cr, q.x - d.x * size * 0.7 - nrm.x * size * 0.7, q.y - d.y * size * 0.7 - nrm.y * size * 0.7);
    cairo_close_path(cr);
    cairo_fill(cr);
  }
}

void draw_tours(cairo_t* cr, const Scene& sc, const Layout& f, double unit) {
  for (size_t t = 0; t < sc.tours.size(); ++t) {
    double r, g, b;
    robot_colour(static_cast<int>(t), r, g, b);
    cairo_set_source_rgb(cr, r, g, b);
    cairo_set_line_width(cr, 2.0 * unit);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    ring_path(cr, f, sc.tours[t], false);
    cairo_stroke(cr);
    std::vector<Point> px;
    for (const Point& p : sc.tours[t]) px.push_back(f.to_px(p));
    draw_arrows(cr, px, std::clamp(sc.arrows_per_tour, 0, 100), 7.5 * unit);
  }
}

// Whether any robot of the scene ends at a fixed point (the legend lists the end symbol then).
bool has_fixed_end(const Scene& sc) {
  return std::any_of(sc.robot_ends.begin(), sc.robot_ends.end(), [](const auto& e) { return e.has_value(); });
}

// Fills the current path with the current colour and outlines it in black (the point symbols).
void fill_with_outline(cairo_t* cr, double unit) {
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.2 * unit);
  cairo_stroke(cr);
}

void depot_symbol(cairo_t* cr, Point q, double unit) {
  const double s = 7 * unit;
  cairo_set_source_rgb(cr, 1, 0.85, 0);
  cairo_rectangle(cr, q.x - s / 2, q.y - s / 2, s, s);
  fill_with_outline(cr, unit);
}

// A robot's start: a triangle pointing up, filled with `rgb`, black outline.
void start_symbol(cairo_t* cr, Point q, double unit, const double rgb[3]) {
  const double s = 6 * unit;
  cairo_move_to(cr, q.x, q.y - s);
  cairo_line_to(cr, q.x + s, q.y + 0.75 * s);
  cairo_line_to(cr, q.x - s, q.y + 0.75 * s);
  cairo_close_path(cr);
  cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
  fill_with_outline(cr, unit);
}

// A robot's fixed end: a diamond filled with `rgb`, black outline.
void end_symbol(cairo_t* cr, Point q, double unit, const double rgb[3]) {
  const double s = 5.5 * unit;
  cairo_move_to(cr, q.x, q.y - s);
  cairo_line_to(cr, q.x + s, q.y);
  cairo_line_to(cr, q.x, q.y + s);
  cairo_line_to(cr, q.x - s, q.y);
  cairo_close_path(cr);
  cairo_set_source_rgb(cr, rgb[0], rgb[1], rgb[2]);
  fill_with_outline(cr, unit);
}

void draw_robot_ends(cairo_t* cr, const Scene& sc, const Layout& f, double unit) {
  for (size_t t = 0; t < sc.robot_starts.size(); ++t) {
    double rgb[3];
    robot_colour(static_cast<int>(t), rgb[0], rgb[1], rgb[2]);
    if (t < sc.robot_ends.size() && sc.robot_ends[t]) end_symbol(cr, f.to_px(*sc.robot_ends[t]), unit, rgb);
    start_symbol(cr, f.to_px(sc.robot_starts[t]), unit, rgb);
  }
}

// Visit order 1, 2, ... of each tour's goals, in the tour's colour, up and right of the goal.
void draw_labels(cairo_t* cr, const Scene& sc, const Layout& f, double unit) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, 10 * unit);
  for (size_t t = 0; t < sc.tour_goals.size(); ++t) {
    double r, g, b;
    robot_colour(static_cast<int>(t), r, g, b);
    cairo_set_source_rgb(cr, r, g, b);
    for (size_t j = 0; j < sc.tour_goals[t].size(); ++j) {
      const Point q = f.to_px(sc.tour_goals[t][j]);
      cairo_move_to(cr, q.x + 3.5 * unit, q.y - 3.5 * unit);
      cairo_show_text(cr, fmt::format("{}", j + 1).c_str());
    }
  }
}

void draw_map(cairo_t* cr, const Scene& sc, const Layout& f, double unit) {
  if (sc.grid) draw_grid(cr, sc, f);
  if (sc.domain) draw_domain(cr, sc, f, unit);
  if (sc.partition) draw_partition(cr, *sc.partition, f, unit);
  draw_coverage(cr, sc, f);
  draw_rings(cr, sc, f, unit);
  cairo_set_source_rgba(cr, 0.85, 0.1, 0.1, 0.8);
  for (const Point& p : sc.marks) {
    const Point q = f.to_px(p);
    cairo_arc(cr, q.x, q.y, 1.8 * unit, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  draw_tours(cr, sc, f, unit);
  cairo_set_source_rgb(cr, 0, 0, 0);
  for (const Point& c : sc.cities) {
    const Point q = f.to_px(c);
    cairo_arc(cr, q.x, q.y, 2.6 * unit, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  if (sc.depot) depot_symbol(cr, f.to_px(*sc.depot), unit);
  draw_robot_ends(cr, sc, f, unit);
  if (sc.labels) draw_labels(cr, sc, f, unit);
}

// Legend column on the right: title, one swatch per tour, the depot symbol, extra lines, and the
// scale bar (a black bar of f.bar.px pixels with its label under it).
void draw_legend(cairo_t* cr, const Scene& sc, const Layout& f, double unit) {
  const double lx = f.width_px - f.legend_w + 10 * unit;
  double ly = 24 * unit;
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 13 * unit);
  auto text = [&](double x, const std::string& s) {
    cairo_move_to(cr, x, ly);
    cairo_show_text(cr, text::escape_invalid_utf8(s).c_str());
  };
  if (!sc.title.empty()) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(lx, sc.title);
    ly += 22 * unit;
  }
  for (size_t t = 0; t < sc.tour_labels.size(); ++t) {
    double r, g, b;
    robot_colour(static_cast<int>(t), r, g, b);
    cairo_set_source_rgb(cr, r, g, b);
    cairo_rectangle(cr, lx, ly - 10 * unit, 18 * unit, 8 * unit);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(lx + 24 * unit, sc.tour_labels[t]);
    ly += 18 * unit;
  }
  if (sc.depot) {
    depot_symbol(cr, {lx + 9 * unit, ly - 6 * unit}, unit);
    text(lx + 24 * unit, sc.robot_starts.empty() ? "depot (start and end)" : "depot");
    ly += 18 * unit;
  }
  if (!sc.robot_starts.empty()) {
    const double grey[3] = {0.6, 0.6, 0.6};
    start_symbol(cr, {lx + 9 * unit, ly - 5 * unit}, unit, grey);
    text(lx + 24 * unit, "robot start");
    ly += 18 * unit;
    if (has_fixed_end(sc)) {
      end_symbol(cr, {lx + 9 * unit, ly - 5 * unit}, unit, grey);
      text(lx + 24 * unit, "robot end (fixed)");
      ly += 18 * unit;
    }
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  for (const std::string& s : sc.legend) {
    text(lx, s);
    ly += 18 * unit;
  }
  ly += 8 * unit;
  cairo_rectangle(cr, lx, ly - 5 * unit, f.bar.px, 5 * unit);
  cairo_fill(cr);
  ly += 16 * unit;
  text(lx, f.bar.label);
}

void draw(cairo_t* cr, const Scene& sc, const Layout& f) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  const double unit = std::max(1.0, f.width_px / 1000.0);  // line width scale
  draw_map(cr, sc, f, unit);
  draw_legend(cr, sc, f, unit);
}

}  // namespace

ScaleBar round_scale_bar(double max_world, const std::string& unit) {
  ScaleBar bar;
  const int k = static_cast<int>(std::floor(std::log10(max_world)));
  const double p = std::pow(10.0, k);
  for (double m : {1.0, 2.0, 5.0})
    if (m * p <= max_world * (1 + 1e-12)) bar.world_length = m * p;
  if (bar.world_length == 0) bar.world_length = p;  // rounding at an exact power of ten
  bar.label = fmt::format("{:.{}f} {}", bar.world_length, std::max(0, -k), unit);
  return bar;
}

Layout picture_layout(const Scene& sc, int width_px) {
  width_px = std::clamp(width_px, 100, 8000);
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  auto grow = [&](Point p) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  };
  if (sc.domain) {
    for (const Point& p : sc.domain->border()) grow(p);
  }
  for (const Point& p : sc.cities) grow(p);
  if (sc.depot) grow(*sc.depot);
  for (const Point& p : sc.robot_starts) grow(p);
  for (const auto& e : sc.robot_ends)
    if (e) grow(*e);
  for (const auto& t : sc.tours)
    for (const Point& p : t) grow(p);
  if (!std::isfinite(x0)) {
    x0 = y0 = 0;
    x1 = y1 = 1;
  }
  Layout f;
  const double w = std::max(x1 - x0, 1e-12), h = std::max(y1 - y0, 1e-12);
  f.width_px = width_px;
  f.legend_w = 0.24 * width_px;
  f.margin = 0.02 * width_px;
  const double draw_w = width_px - f.legend_w - 2 * f.margin;
  f.px_per_unit = draw_w / w;
  f.x0 = x0;
  f.y0 = y0;
  const size_t rows = 6 + sc.tour_labels.size() + sc.legend.size() + (sc.depot ? 1 : 0) + (sc.robot_starts.empty() ? 0 : 1) +
                      (has_fixed_end(sc) ? 1 : 0);  // + title, scale bar
  f.height_px = std::max(h * f.px_per_unit + 2 * f.margin, 24.0 * rows * width_px / 1000.0);
  // The bar fits the legend column and is at most a quarter of the drawing's width.
  const double wpu = sc.world_per_unit > 0 ? sc.world_per_unit : (sc.domain ? sc.domain->scale() : 1.0);
  const double max_px = std::min(0.25 * draw_w, f.legend_w - 30.0 * width_px / 1000.0);
  f.bar = round_scale_bar(max_px / f.px_per_unit * wpu, sc.unit);
  f.bar.px = f.bar.world_length / wpu * f.px_per_unit;
  return f;
}

std::string render_picture(const Scene& sc, ImageFormat format, int width_px) {
  const Layout f = picture_layout(sc, width_px);
  width_px = static_cast<int>(f.width_px);
  const double h_px = f.height_px;
  std::string bytes;
  cairo_surface_t* surf = nullptr;
  if (format == ImageFormat::Svg)
    surf = cairo_svg_surface_create_for_stream(append_bytes, &bytes, width_px, h_px);
  else
    surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_px, static_cast<int>(std::ceil(h_px)));
  cairo_t* cr = cairo_create(surf);
  draw(cr, sc, f);
  cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surf);
  if (st == CAIRO_STATUS_SUCCESS && format == ImageFormat::Png)
    st = cairo_surface_write_to_png_stream(surf, append_bytes, &bytes);
  cairo_surface_finish(surf);  // flushes the SVG stream
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surf);
  cairo_surface_destroy(surf);
  if (st != CAIRO_STATUS_SUCCESS) throw InputError(fmt::format("cannot draw the picture ({})", cairo_status_to_string(st)));
  return bytes;
}

void render_scene(const Scene& sc, const std::string& path, ImageFormat format, int width_px) {
  io::write_output_file(path, render_picture(sc, format, width_px));
}

void finish_surface(cairo_surface_t* surf, const std::string& path, ImageFormat format) {
  cairo_status_t st = cairo_surface_status(surf);
  if (st == CAIRO_STATUS_SUCCESS && format == ImageFormat::Png) st = cairo_surface_write_to_png(surf, path.c_str());
  cairo_surface_finish(surf);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surf);
  cairo_surface_destroy(surf);
  if (st != CAIRO_STATUS_SUCCESS)
    throw InputError(fmt::format("{}: cannot write picture ({})", path, cairo_status_to_string(st)));
}

}  // namespace polymtsp::viz
