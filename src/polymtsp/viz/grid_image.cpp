#include "polymtsp/viz/grid_image.hpp"

#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/viz/render.hpp"

namespace polymtsp::viz {

namespace {

cairo_status_t append_png(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

// 0xRRGGBB of one pixel: what the grid says, and what the import made of it.
std::uint32_t pixel_colour(const grid::GridMap& m, int c, int r) {
  const bool kept = m.free.at(c, r);
  const grid::Cell cell = m.grid.cell(c, r);
  if (kept) return cell == grid::Cell::Free ? 0xFFFFFF : (cell == grid::Cell::Unknown ? 0xE8E8E8 : 0xF4B0B0);  // speck
  if (cell == grid::Cell::Free) return 0xC8DCF0;                                                               // dropped
  return cell == grid::Cell::Unknown ? 0xA0A0A0 : 0x000000;
}

template <class Colour>
cairo_surface_t* grid_surface(const grid::OccupancyGrid& g, Colour colour) {
  const int w = g.width, h = g.height;
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) return s;
  cairo_surface_flush(s);
  unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int r = 0; r < h; ++r) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<size_t>(r) * stride);
    for (int c = 0; c < w; ++c) row[c] = colour(c, r);
  }
  cairo_surface_mark_dirty(s);
  return s;
}

// A scale bar in metres in the lower-left corner, on a white box so it reads over any cells:
// a black bar of grid_scale_bar(...).px pixels with its label to the right.
void draw_scale_bar(cairo_t* cr, const ScaleBar& bar, int out_h, double unit) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 13 * unit);
  cairo_text_extents_t te;
  cairo_text_extents(cr, bar.label.c_str(), &te);
  const double x = 8 * unit, y = out_h - 8 * unit;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_rectangle(cr, x - 4 * unit, y - 20 * unit, bar.px + te.x_advance + 18 * unit, 24 * unit);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, x, y - 9 * unit, bar.px, 5 * unit);
  cairo_fill(cr);
  cairo_move_to(cr, x + bar.px + 6 * unit, y - 3 * unit);
  cairo_show_text(cr, bar.label.c_str());
}

}  // namespace

ScaleBar grid_scale_bar(const grid::OccupancyGrid& g, int width_px) {
  width_px = std::clamp(width_px, 100, 8000);
  const double k = double(width_px) / g.width;  // picture pixels per grid pixel
  ScaleBar bar = round_scale_bar(0.25 * g.width * g.resolution, "m");
  bar.px = bar.world_length / g.resolution * k;
  return bar;
}

cairo_surface_t* grid_grey_surface(const grid::OccupancyGrid& g) {
  return grid_surface(g, [&](int c, int r) -> std::uint32_t {
    const grid::Cell cell = g.cell(c, r);
    return cell == grid::Cell::Free ? 0xFFFFFF : (cell == grid::Cell::Unknown ? 0xC8C8C8 : 0x505050);
  });
}

std::string render_grid_picture(const grid::GridMap& m, int width_px) {
  width_px = std::clamp(width_px, 100, 8000);
  const int w = m.grid.width, h = m.grid.height;
  const double k = double(width_px) / w;  // picture pixels per grid pixel
  const int out_h = std::max(1, static_cast<int>(std::ceil(h * k)));
  cairo_surface_t* img = grid_surface(m.grid, [&](int c, int r) { return pixel_colour(m, c, r); });
  cairo_surface_t* surf = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_px, out_h);
  cairo_t* cr = cairo_create(surf);
  cairo_scale(cr, k, k);
  cairo_set_source_surface(cr, img, 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_paint(cr);
  // The polygon, in lattice coordinates (quarter pixels, y up) -> image pixels (y down).
  for (const auto& ring : m.rings) {
    for (size_t i = 0; i < ring.size(); ++i) {
      const double x = double(ring[i].x) / grid::kQuarter, y = h - double(ring[i].y) / grid::kQuarter;
      i == 0 ? cairo_move_to(cr, x, y) : cairo_line_to(cr, x, y);
    }
    cairo_close_path(cr);
  }
  cairo_set_source_rgb(cr, 0.9, 0.1, 0.1);
  cairo_set_line_width(cr, std::max(0.35, 1.2 / k));
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cr);
  cairo_identity_matrix(cr);
  draw_scale_bar(cr, grid_scale_bar(m.grid, width_px), out_h, std::max(1.0, width_px / 1000.0));
  cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  std::string bytes;
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_write_to_png_stream(surf, append_png, &bytes);
  cairo_surface_destroy(surf);
  cairo_surface_destroy(img);
  if (st != CAIRO_STATUS_SUCCESS) throw InputError(fmt::format("cannot draw the grid picture ({})", cairo_status_to_string(st)));
  return bytes;
}

}  // namespace polymtsp::viz
