// Pictures users can read (issue 13 item 6): the scale bar, direction arrows and visit-order
// labels are checked in the SVG cairo writes (its drawn paths parsed back), and the sensing
// shading against the segment-walk visibility test and the pixels of the PNG.
#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <regex>
#include <sstream>

#include "polymtsp/geometry/clearance.hpp"
#include "polymtsp/geometry/predicates.hpp"
#include "polymtsp/sensing/sensor_placement.hpp"
#include "polymtsp/viz/grid_image.hpp"
#include "polymtsp/viz/render.hpp"

using namespace polymtsp;
using geometry::Point;

namespace {

// A path cairo's SVG surface drew (glyph outlines in <defs> are left out): its style and the
// points of its M/L commands; `curved` when it has C commands (circles, glyphs).
struct SvgPath {
  std::string style;
  std::vector<Point> pts;
  bool curved = false;
  double min_x() const {
    return std::min_element(pts.begin(), pts.end(), [](Point a, Point b) { return a.x < b.x; })->x;
  }
  double max_x() const {
    return std::max_element(pts.begin(), pts.end(), [](Point a, Point b) { return a.x < b.x; })->x;
  }
  double min_y() const {
    return std::min_element(pts.begin(), pts.end(), [](Point a, Point b) { return a.y < b.y; })->y;
  }
  double max_y() const {
    return std::max_element(pts.begin(), pts.end(), [](Point a, Point b) { return a.y < b.y; })->y;
  }
};

std::vector<SvgPath> drawn_paths(const std::string& svg) {
  const size_t body = svg.find("</defs>");
  const std::string s = svg.substr(body == std::string::npos ? 0 : body);
  std::vector<SvgPath> out;
  const std::regex re(R"re(<path style="([^"]*)" d="([^"]*)")re");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), re); it != std::sregex_iterator(); ++it) {
    SvgPath p;
    p.style = (*it)[1];
    std::istringstream in((*it)[2].str());
    std::string tok;
    bool after_close = false;
    while (in >> tok) {
      if (tok == "C") {
        p.curved = true;
        double v;
        for (int k = 0; k < 6; ++k) in >> v;
      } else if (tok == "M" || tok == "L") {
        Point q;
        in >> q.x >> q.y;
        if (!after_close) p.pts.push_back(q);  // the "Z M x y" cairo appends repeats the start
      } else if (tok == "Z") {
        after_close = true;
      }
    }
    if (!p.pts.empty()) out.push_back(std::move(p));
  }
  return out;
}

// PNG bytes -> cairo image surface (the caller checks the status and destroys it).
cairo_surface_t* decode_png(const std::string& png) {
  struct Reader {
    const std::string* s;
    size_t at = 0;
  } rd{&png};
  return cairo_image_surface_create_from_png_stream(
      [](void* c, unsigned char* data, unsigned int n) {
        auto* r = static_cast<Reader*>(c);
        if (r->at + n > r->s->size()) return CAIRO_STATUS_READ_ERROR;
        std::copy_n(r->s->data() + r->at, n, data);
        r->at += n;
        return CAIRO_STATUS_SUCCESS;
      },
      &rd);
}

size_t count_glyphs(const std::string& svg) {
  size_t n = 0;
  for (size_t at = svg.find("<use xlink:href=\"#glyph"); at != std::string::npos;
       at = svg.find("<use xlink:href=\"#glyph", at + 1))
    ++n;
  return n;
}

bool filled(const SvgPath& p) { return p.style.find("stroke:none") != std::string::npos; }

geometry::Domain square(double side, double scale, std::vector<geometry::Ring> holes = {}) {
  return geometry::Domain({{0, 0}, {side, 0}, {side, side}, {0, side}}, std::move(holes), scale);
}

bool in_convex(const std::vector<Point>& poly, Point p) {
  for (size_t i = 0; i < poly.size(); ++i)
    if (geometry::orientation(poly[i], poly[(i + 1) % poly.size()], p) == geometry::Orientation::Clockwise) return false;
  return true;
}

bool in_region(const std::vector<std::vector<Point>>& pieces, Point loc, double range, Point p) {
  if (geometry::distance(loc, p) > range) return false;
  for (const auto& piece : pieces)
    if (in_convex(piece, p)) return true;
  return false;
}

}  // namespace

TEST(VizScaleBar, RoundLengthIsOneTwoOrFiveTimesAPowerOfTen) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> e(-3, 4);
  for (int i = 0; i < 2000; ++i) {
    const double max = std::pow(10.0, e(rng));
    const viz::ScaleBar b = viz::round_scale_bar(max, "m");
    ASSERT_LE(b.world_length, max * (1 + 1e-12)) << max;
    ASSERT_GT(2.5 * b.world_length, max) << max;  // the next round length (x2, x2.5) would be too long
    const double mant = b.world_length / std::pow(10.0, std::floor(std::log10(b.world_length) + 1e-12));
    ASSERT_TRUE(std::abs(mant - 1) < 1e-9 || std::abs(mant - 2) < 1e-9 || std::abs(mant - 5) < 1e-9) << b.world_length;
    // The label reads back as the length, in the unit.
    ASSERT_EQ(b.label.substr(b.label.size() - 2), " m");
    ASSERT_NEAR(std::stod(b.label), b.world_length, 1e-9 * b.world_length) << b.label;
  }
  EXPECT_EQ(viz::round_scale_bar(7.3, "m").label, "5 m");
  EXPECT_EQ(viz::round_scale_bar(0.23, "units").label, "0.2 units");
}

// The bar drawn in the SVG is as long, in pixels, as its label's length at the picture's scale,
// where the scale is measured from the drawn border of a known square (not taken from Layout).
TEST(VizScaleBar, SvgBarLengthMatchesLabelTimesScale) {
  for (double scale : {0.5, 1.0, 37.0}) {
    const geometry::Domain d = square(10, scale);
    viz::Scene sc;
    sc.domain = &d;
    sc.unit = "m";
    const std::string svg = viz::render_picture(sc, viz::ImageFormat::Svg, 1000);
    const viz::Layout lay = viz::picture_layout(sc, 1000);
    ASSERT_EQ(lay.bar.label.substr(lay.bar.label.size() - 2), " m");
    const double labelled = std::stod(lay.bar.label);  // world units
    const auto paths = drawn_paths(svg);
    double px_per_unit = -1;
    for (const auto& p : paths)  // the border outline: a stroked 4-gon, square in the picture
      if (!filled(p) && !p.curved && p.pts.size() == 4 && std::abs((p.max_x() - p.min_x()) - (p.max_y() - p.min_y())) < 0.01)
        px_per_unit = (p.max_x() - p.min_x()) / 10;
    ASSERT_GT(px_per_unit, 0) << "border outline not found";
    const double want_px = labelled / scale * px_per_unit;
    int bars = 0;
    for (const auto& p : paths)
      if (filled(p) && p.style.find("fill:rgb(0%,0%,0%)") != std::string::npos && p.pts.size() == 4 &&
          std::abs((p.max_y() - p.min_y()) - 5) < 0.01 && std::abs((p.max_x() - p.min_x()) - want_px) < 0.01)
        ++bars;
    EXPECT_EQ(bars, 1) << "scale " << scale << ": no black bar of " << want_px << " px for " << lay.bar.label;
  }
}

// Three arrows per tour, each a filled triangle on its tour pointing along the direction of travel.
TEST(VizArrows, ThreePerTourPointingAlongTravel) {
  const geometry::Domain d = square(10, 1);
  viz::Scene sc;
  sc.domain = &d;
  sc.depot = Point{1, 1};
  sc.tours = {{{1, 1}, {9, 1}, {9, 9}, {1, 1}}, {{1, 1}, {1, 8}, {5, 5}, {1, 1}}};
  sc.arrows_per_tour = 3;
  const viz::Layout lay = viz::picture_layout(sc, 1000);
  std::vector<std::pair<Point, Point>> segs;  // pixels, in travel order
  for (const auto& t : sc.tours)
    for (size_t i = 1; i < t.size(); ++i) segs.push_back({lay.to_px(t[i - 1]), lay.to_px(t[i])});
  int arrows = 0;
  for (const auto& p : drawn_paths(viz::render_picture(sc, viz::ImageFormat::Svg, 1000))) {
    if (!filled(p) || p.curved || p.pts.size() != 3) continue;
    ++arrows;
    const Point c{(p.pts[0].x + p.pts[1].x + p.pts[2].x) / 3, (p.pts[0].y + p.pts[1].y + p.pts[2].y) / 3};
    Point tip = p.pts[0];
    for (const Point& q : p.pts)
      if (geometry::distance(q, c) > geometry::distance(tip, c)) tip = q;
    // The segment the arrow sits on (nearest to its centroid), and the arrow's direction on it.
    double best = INFINITY;
    Point dir{};
    for (const auto& [a, b] : segs) {
      const double dist = geometry::point_segment_distance(c, a, b);
      if (dist < best) best = dist, dir = b - a;
    }
    EXPECT_LT(best, 3.0);
    EXPECT_GT(geometry::dot(tip - c, dir), 0) << "arrow at (" << c.x << ", " << c.y << ") points against travel";
  }
  EXPECT_EQ(arrows, 6);
}

// --labels: one number per goal (the digits 1..12 are 9 + 2 x 3 = 15 glyphs), none without.
TEST(VizLabels, OneNumberPerGoal) {
  const geometry::Domain d = square(10, 1);
  viz::Scene sc;
  sc.domain = &d;
  sc.depot = Point{5, 5};
  std::vector<Point> goals;
  for (int i = 0; i < 12; ++i) goals.push_back({5 + 4 * std::cos(i * 0.5), 5 + 4 * std::sin(i * 0.5)});
  sc.cities = goals;
  sc.tour_goals = {goals};
  sc.tours = {{{5, 5}}};
  sc.tours[0].insert(sc.tours[0].end(), goals.begin(), goals.end());
  sc.tours[0].push_back({5, 5});
  const size_t without = count_glyphs(viz::render_picture(sc, viz::ImageFormat::Svg));
  sc.labels = true;
  const size_t with = count_glyphs(viz::render_picture(sc, viz::ImageFormat::Svg));
  EXPECT_EQ(with - without, 15u);
}

namespace {

// A 10 x 10 room with a wall (hole) 4..6 x 2..8; the location at (2, 5) sees the left half.
struct WallRoom {
  geometry::Domain d = square(10, 1, {{{4, 2}, {4, 8}, {6, 8}, {6, 2}}});
  mesh::Environment env{d};
  Point loc{2, 5};
  double range = 6;
};

}  // namespace

// The region agrees with the segment-walk visibility test at random points within range.
TEST(VizSensing, VisibleRegionMatchesSegmentWalk) {
  const WallRoom w;
  const auto pieces = sensing::visible_region(w.env, w.loc, w.range);
  ASSERT_FALSE(pieces.empty());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 10);
  int seen = 0, hidden = 0;
  for (int i = 0; i < 4000; ++i) {
    const Point p{u(rng), u(rng)};
    if (w.env.locate(p) < 0) continue;
    const bool want = geometry::distance(w.loc, p) <= w.range && w.env.visible(w.loc, p);
    ASSERT_EQ(in_region(pieces, w.loc, w.range, p), want) << p.x << ", " << p.y;
    (want ? seen : hidden)++;
  }
  EXPECT_GT(seen, 100);
  EXPECT_GT(hidden, 100);
  EXPECT_FALSE(in_region(pieces, w.loc, w.range, {7, 5}));  // behind the wall, 5 < range away
  EXPECT_TRUE(in_region(pieces, w.loc, w.range, {2, 9}));
}

// In the PNG, the point behind the wall is not shaded (white), a visible one is (green tint).
TEST(VizSensing, PngShadesOnlyWhatIsSeen) {
  const WallRoom w;
  viz::Scene sc;
  sc.domain = &w.env.domain();
  sc.cities = {w.loc};
  sc.coverage_radii = {w.range};
  sc.coverage_regions = sensing::visible_regions({&w.env}, sc.cities, w.range);
  cairo_surface_t* img = decode_png(viz::render_picture(sc, viz::ImageFormat::Png, 1000));
  ASSERT_EQ(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
  const viz::Layout lay = viz::picture_layout(sc, 1000);
  auto pixel = [&](Point p) {
    const Point q = lay.to_px(p);
    cairo_surface_flush(img);
    const auto* row = cairo_image_surface_get_data(img) + static_cast<size_t>(q.y) * cairo_image_surface_get_stride(img);
    return reinterpret_cast<const uint32_t*>(row)[static_cast<int>(q.x)] & 0xFFFFFF;
  };
  EXPECT_EQ(pixel({7, 5}), 0xFFFFFFu);  // behind the wall: plain free space
  EXPECT_EQ(pixel({9, 9}), 0xFFFFFFu);  // out of range
  const uint32_t seen = pixel({2, 8});
  EXPECT_NE(seen, 0xFFFFFFu);
  EXPECT_GT((seen >> 8) & 0xFF, (seen >> 16) & 0xFF);  // green above red: the green tint
  cairo_surface_destroy(img);
}

// import-grid's picture: a black bar of the scale bar's length in pixels in the bottom-left
// corner, `world_length / resolution` grid pixels long at the picture's zoom.
TEST(VizGridPicture, ScaleBarLengthInPixels) {
  grid::OccupancyGrid g;
  g.width = 200;
  g.height = 120;
  g.resolution = 0.05;
  g.value.assign(static_cast<size_t>(g.width) * g.height, 0);
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c)
      if (r < 2 || c < 2 || r >= g.height - 2 || c >= g.width - 2) g.value[static_cast<size_t>(r) * g.width + c] = 100;
  const grid::GridMap m = grid::polygon_from_grid(g, {});
  const viz::ScaleBar bar = viz::grid_scale_bar(g, 1000);
  EXPECT_EQ(bar.label, "2 m");  // largest round length within a quarter of 10 m
  EXPECT_NEAR(bar.px, 2 / 0.05 * (1000.0 / 200), 1e-9);
  const std::string png = viz::render_grid_picture(m, 1000);
  cairo_surface_t* img = decode_png(png);
  ASSERT_EQ(cairo_surface_status(img), CAIRO_STATUS_SUCCESS);
  // The longest run of black pixels in the bottom 40 rows, above the map's own 10-pixel black
  // border wall, is the bar.
  const int h = cairo_image_surface_get_height(img), stride = cairo_image_surface_get_stride(img);
  const auto* data = cairo_image_surface_get_data(img);
  int longest = 0;
  for (int r = h - 40; r < h - 11; ++r) {
    const auto* row = reinterpret_cast<const uint32_t*>(data + static_cast<size_t>(r) * stride);
    for (int c = 0, run = 0; c < cairo_image_surface_get_width(img); ++c) {
      run = (row[c] & 0xFFFFFF) == 0 ? run + 1 : 0;
      longest = std::max(longest, run);
    }
  }
  EXPECT_NEAR(longest, bar.px, 1.0);
  cairo_surface_destroy(img);
}
