#include "polymtsp/viz/chart.hpp"

#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "polymtsp/geometry/error.hpp"

namespace polymtsp::viz {

namespace {

// Plot area and axis mapping of a chart: data (x, y) to pixels, in log10 where the axis is log.
struct Frame {
  const ChartSpec& spec;
  int W, H;
  double L = 80, R = 200, T = 50, B = 60;     // margins, px (the legend sits in the right one)
  double ax0 = 0, ax1 = 1, ay0 = 0, ay1 = 1;  // axis ranges, in axis units (log10 for a log axis)

  bool shown(double x, double y) const { return (!spec.log_x || x > 0) && (!spec.log_y || y > 0); }
  double fx(double x) const { return spec.log_x ? std::log10(x) : x; }
  double fy(double y) const { return spec.log_y ? std::log10(y) : y; }
  double px(double x) const { return L + (fx(x) - ax0) / (ax1 - ax0) * (W - L - R); }
  double py(double y) const { return H - B - (fy(y) - ay0) / (ay1 - ay0) * (H - T - B); }
};

// An axis range [a0, a1] in axis units from data in [v0, v1] (already in axis units): whole
// decades for a log axis, never empty.
void axis_range(double v0, double v1, bool log, double& a0, double& a1) {
  a0 = v0;
  a1 = v1;
  if (log) {
    a0 = std::floor(a0);
    a1 = std::ceil(a1);
  }
  if (a1 == a0) a1 = a0 + 1;
}

Frame frame_of(const ChartSpec& spec, int W, int H) {
  Frame f{spec, W, H};
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (const auto& s : spec.series)
    for (auto [x, y] : s.points) {
      if (!f.shown(x, y)) continue;
      x0 = std::min(x0, f.fx(x)), x1 = std::max(x1, f.fx(x));
      y0 = std::min(y0, f.fy(y)), y1 = std::max(y1, f.fy(y));
    }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = f.fy(1), y1 = f.fy(10);
  axis_range(x0, x1, spec.log_x, f.ax0, f.ax1);
  axis_range(y0, y1, spec.log_y, f.ay0, f.ay1);
  if (!spec.log_y && std::isfinite(spec.y_min) && std::isfinite(spec.y_max) && spec.y_min < spec.y_max)
    f.ay0 = spec.y_min, f.ay1 = spec.y_max;
  return f;
}

void text_at(cairo_t* cr, double x, double y, const std::string& s) {
  cairo_move_to(cr, x, y);
  cairo_show_text(cr, s.c_str());
}

// Title, frame, tick labels (decades with a faint grid line on log axes) and axis labels.
void draw_axes(cairo_t* cr, const Frame& f) {
  const ChartSpec& spec = f.spec;
  cairo_set_font_size(cr, 13);
  cairo_set_source_rgb(cr, 0, 0, 0);
  text_at(cr, f.L, 30, spec.title);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, f.L, f.T, f.W - f.L - f.R, f.H - f.T - f.B);
  cairo_stroke(cr);
  cairo_set_font_size(cr, 11);
  auto grid = [&](double x0, double y0, double x1, double y1) {
    cairo_set_source_rgba(cr, 0, 0, 0, 0.15);
    cairo_move_to(cr, x0, y0);
    cairo_line_to(cr, x1, y1);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
  };
  if (spec.log_y) {
    for (double e = f.ay0; e <= f.ay1 + 1e-9; e += 1) {
      const double y = f.py(std::pow(10.0, e));
      grid(f.L, y, f.W - f.R, y);
      text_at(cr, 10, y + 4, fmt::format("{:g}", std::pow(10.0, e)));
    }
  } else {
    for (int i = 0; i <= 5; ++i) {
      const double v = f.ay0 + (f.ay1 - f.ay0) * i / 5;
      text_at(cr, 10, f.py(v) + 4, fmt::format("{:.3g}", v));
    }
  }
  if (spec.log_x) {
    for (double e = f.ax0; e <= f.ax1 + 1e-9; e += 1) {
      const double x = f.px(std::pow(10.0, e));
      grid(x, f.T, x, f.H - f.B);
      text_at(cr, x - 10, f.H - f.B + 18, fmt::format("{:g}", std::pow(10.0, e)));
    }
  } else {
    for (int i = 0; i <= 5; ++i) {
      const double v = f.ax0 + (f.ax1 - f.ax0) * i / 5;
      text_at(cr, f.px(v) - 10, f.H - f.B + 18, fmt::format("{:.0f}", v));
    }
  }
  text_at(cr, (f.W - f.R + f.L) / 2 - 40, f.H - 15, spec.x_label);
  cairo_save(cr);
  cairo_move_to(cr, 50, (f.H + f.T) / 2 + 40);
  cairo_rotate(cr, -M_PI / 2);
  cairo_show_text(cr, spec.y_label.c_str());
  cairo_restore(cr);
}

// Series i: its line, its dots (spec.markers) and its legend entry.
void draw_series(cairo_t* cr, const Frame& f, size_t i) {
  const Series& s = f.spec.series[i];
  double r, g, b;
  robot_colour(static_cast<int>(i), r, g, b);
  cairo_set_source_rgb(cr, r, g, b);
  cairo_set_line_width(cr, 2);
  bool first = true;
  for (auto [x, y] : s.points) {
    if (!f.shown(x, y)) continue;
    if (first)
      cairo_move_to(cr, f.px(x), f.py(y));
    else
      cairo_line_to(cr, f.px(x), f.py(y));
    first = false;
  }
  cairo_stroke(cr);
  if (f.spec.markers)
    for (auto [x, y] : s.points) {
      if (!f.shown(x, y)) continue;
      cairo_arc(cr, f.px(x), f.py(y), 3.5, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  cairo_rectangle(cr, f.W - f.R + 15, f.T + 10 + 20 * i, 16, 8);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  text_at(cr, f.W - f.R + 38, f.T + 18 + 20 * i, s.label);
}

}  // namespace

void render_chart(const ChartSpec& spec, const std::string& path, ImageFormat format, int W, int H) {
  const Frame f = frame_of(spec, W, H);
  cairo_surface_t* surf = format == ImageFormat::Svg ? cairo_svg_surface_create(path.c_str(), W, H)
                                                     : cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
  cairo_t* cr = cairo_create(surf);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  draw_axes(cr, f);
  for (size_t i = 0; i < spec.series.size(); ++i) draw_series(cr, f, i);
  cairo_destroy(cr);
  finish_surface(surf, path, format);
}

}  // namespace polymtsp::viz
