#pragma once
// A small line chart drawn with cairo to SVG or PNG: time against problem size (the report's
// Figure 8) and fractions of runs against time (time-to-target, log time axis).
#include <cmath>
#include <string>
#include <vector>

#include "polymtsp/viz/render.hpp"

namespace polymtsp::viz {

struct Series {
  std::string label;
  std::vector<std::pair<double, double>> points;  ///< (x, y), sorted by x
};

struct ChartSpec {
  std::string title, x_label, y_label;
  bool log_y = true;    ///< logarithmic y axis (points with y <= 0 are left out)
  bool log_x = false;   ///< logarithmic x axis, ticks at powers of 10 (points with x <= 0 are left out)
  bool markers = true;  ///< a dot at every point (off for step curves drawn as many points)
  /// Fixed linear y range (both finite, y_min < y_max), e.g. [0, 1] for fractions; NaN: from the data.
  double y_min = NAN, y_max = NAN;
  std::vector<Series> series;
};

/// Writes the chart; throws InputError when the file cannot be written.
void render_chart(const ChartSpec& spec, const std::string& path, ImageFormat format, int width_px = 900, int height_px = 560);

}  // namespace polymtsp::viz
