// ROS map_server grids -> polygons (issue 13 items 1-3): map_server's cell semantics, the image
// readers, and the conservative polygon (never a point of a non-free pixel), valid as a Domain.
#include <gtest/gtest.h>
#include <png.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "polymtsp/geometry/domain.hpp"
#include "polymtsp/geometry/error.hpp"
#include "polymtsp/grid/grid_map.hpp"
#include "polymtsp/grid/image.hpp"
#include "polymtsp/grid/map_yaml.hpp"
#include "polymtsp/grid/occupancy_grid.hpp"
#include "polymtsp/io/load_problem.hpp"
#include "polymtsp/io/map_file.hpp"
#include "polymtsp/plan.hpp"
#include "polymtsp/problem/problem.hpp"
#include "polymtsp/problem/solution.hpp"
#include "polymtsp/text/sha256.hpp"
#include "support/data_path.hpp"

using namespace polymtsp;
using geometry::Point;

namespace {

grid::OccupancyGrid blank_grid(int w, int h, double res = 0.05, std::int8_t fill = 0) {
  grid::OccupancyGrid g;
  g.source = "synthetic.pgm";
  g.width = w;
  g.height = h;
  g.resolution = res;
  g.value.assign(static_cast<size_t>(w) * h, fill);
  return g;
}

bool same_ring(const geometry::Ring& a, const geometry::Ring& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y) return false;
  return true;
}

void set(grid::OccupancyGrid& g, int c, int r, std::int8_t v) {
  if (c >= 0 && r >= 0 && c < g.width && r < g.height) g.value[static_cast<size_t>(r) * g.width + c] = v;
}

struct PropertyResult {
  int inside = 0;      // sampled points inside the polygon
  int violations = 0;  // of them, in a pixel that is not free
};

// The property of item 2: sample points uniformly over the map's box; every point the polygon
// contains lies in a pixel of the chosen free space (strictly_free: and free in the grid itself,
// for imports without speck removal).
PropertyResult sample_property(const grid::GridMap& m, const geometry::Domain& d, int samples, uint64_t seed,
                               bool strictly_free) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(d.min_x(), d.max_x()), uy(d.min_y(), d.max_y());
  PropertyResult r;
  for (int i = 0; i < samples; ++i) {
    const Point p{ux(rng), uy(rng)};
    if (d.locate(p) != geometry::PointLocation::Inside) continue;
    ++r.inside;
    const auto [c, row] = grid::pixel_of(m.grid, p);
    const bool ok = c >= 0 && row >= 0 && c < m.grid.width && row < m.grid.height && m.free.at(c, row) &&
                    (!strictly_free || m.grid.cell(c, row) == grid::Cell::Free);
    r.violations += !ok;
  }
  return r;
}

geometry::Domain domain_of(const grid::GridMap& m) { return geometry::Domain(m.border, m.holes, 1.0); }

// The synthetic map of the issue: 1-pixel diagonal walls (touching at corners), 50 lidar
// specks, an unknown region and a free island inside a walled room.
grid::OccupancyGrid synthetic_grid(uint64_t seed) {
  const int W = 160, H = 100;
  grid::OccupancyGrid g = blank_grid(W, H);
  for (int c = 0; c < W; ++c) set(g, c, 0, 100), set(g, c, H - 1, 100);
  for (int r = 0; r < H; ++r) set(g, 0, r, 100), set(g, W - 1, r, 100);
  for (int i = 0; i < 40; ++i) {  // an X of 1-pixel diagonal walls: 8-connected only
    set(g, 20 + i, 20 + i, 100);
    set(g, 59 - i, 20 + i, 100);
  }
  for (int i = 0; i < 30; ++i) set(g, 80 + i, 70 - i, 100);  // a free-standing diagonal wall
  for (int dc = -12; dc <= 12; ++dc) {                       // a diamond of diagonal walls: closed for 4-connected free space
    set(g, 40 + dc, 82 + (12 - std::abs(dc)), 100);
    set(g, 40 + dc, 82 - (12 - std::abs(dc)), 100);
  }
  for (int r = 60; r < 90; ++r)  // an unknown region
    for (int c = 120; c < 150; ++c) set(g, c, r, -1);
  for (int c = 110; c <= 140; ++c) set(g, c, 10, 100), set(g, c, 40, 100);  // a walled room ...
  for (int r = 10; r <= 40; ++r) set(g, 110, r, 100), set(g, 140, r, 100);  // ... whose inside is a free island
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> uc(2, W - 3), ur(2, H - 3);
  int specks = 0;
  while (specks < 50) {  // single-pixel lidar noise in open free space
    const int c = uc(rng), r = ur(rng);
    if (c >= 108 && c <= 142 && r >= 8 && r <= 42) continue;  // not in the room
    if (std::abs(c - 40) + std::abs(r - 82) <= 13) continue;  // nor in the diamond
    bool open = true;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) open = open && g.at(c + dc, r + dr) == 0;
    if (!open) continue;
    set(g, c, r, 100);
    ++specks;
  }
  return g;
}

std::string write_temp(const std::string& name, const std::string& bytes) {
  const auto dir = std::filesystem::temp_directory_path() / ("polymtsp_grid_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string yaml_for(const std::string& image, const std::string& extra = "") {
  return "image: " + image +
         "\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra;
}

// PGM P5 bytes of a trinary grid as map_saver writes it: 254 free, 0 occupied, 205 unknown.
std::string pgm_of(const grid::OccupancyGrid& g) {
  std::string s = "P5\n# test\n" + std::to_string(g.width) + " " + std::to_string(g.height) + "\n255\n";
  for (std::int8_t v : g.value) s += static_cast<char>(v == 0 ? 254 : (v < 0 ? 205 : 0));
  return s;
}

// 8-bit PNG through libpng's simplified writer: format PNG_FORMAT_GRAY, _GA, _RGB or _RGBA.
std::string png_of(int w, int h, png_uint_32 format, const std::vector<unsigned char>& px) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  img.width = w;
  img.height = h;
  img.format = format;
  png_alloc_size_t size = 0;
  EXPECT_TRUE(png_image_write_to_memory(&img, nullptr, &size, 0, px.data(), 0, nullptr));
  std::string out(size, '\0');
  EXPECT_TRUE(png_image_write_to_memory(&img, out.data(), &size, 0, px.data(), 0, nullptr));
  out.resize(size);
  return out;
}

grid::MapYaml trinary_yaml(bool negate = false, grid::MapMode mode = grid::MapMode::Trinary) {
  grid::MapYaml y;
  y.resolution = 0.05;
  y.occupied_thresh = 0.65;
  y.free_thresh = 0.25;
  y.negate = negate;
  y.mode = mode;
  return y;
}

}  // namespace

// nav2_map_server's thresholds: occ = 1 - shade (negate: shade), strict comparisons.
TEST(GridCells, TrinaryScaleRawAsMapServer) {
  grid::Image img;
  img.width = 6;
  img.height = 1;
  img.samples = {254, 0, 205, 191, 192, 128};  // occ = 0.0039, 1, 0.196, 0.2510, 0.2471, 0.498
  const std::vector<int> trinary = {0, 100, 0, -1, 0, -1};
  for (int c = 0; c < 6; ++c) EXPECT_EQ(grid::cell_value(img, c, 0, trinary_yaml()), trinary[c]) << c;
  // negate: occ = shade, so white is occupied and black free.
  EXPECT_EQ(grid::cell_value(img, 0, 0, trinary_yaml(true)), 100);
  EXPECT_EQ(grid::cell_value(img, 1, 0, trinary_yaml(true)), 0);
  // scale: between the thresholds rint(100 (occ - free) / (occ_th - free)); 128: occ 0.498 -> 62.
  EXPECT_EQ(grid::cell_value(img, 5, 0, trinary_yaml(false, grid::MapMode::Scale)), 62);
  // raw: the shade x 255 itself when 0..100, else unknown; negate ignored.
  img.samples = {0, 100, 101, 255, 37, 0};
  const std::vector<int> raw = {0, 100, -1, -1, 37, 0};
  for (int c = 0; c < 6; ++c) EXPECT_EQ(grid::cell_value(img, c, 0, trinary_yaml(true, grid::MapMode::Raw)), raw[c]) << c;
}

TEST(GridCells, AlphaAsMapServerReadsIt) {
  grid::Image img;
  img.width = 2;
  img.height = 1;
  img.channels = 2;  // grey + alpha
  img.samples = {254, 255, 254, 0};
  // trinary averages alpha in: (3 x 254 + 0) / 4 = 190.5 -> occ 0.253 -> unknown.
  EXPECT_EQ(grid::cell_value(img, 0, 0, trinary_yaml()), 0);
  EXPECT_EQ(grid::cell_value(img, 1, 0, trinary_yaml()), -1);
  // scale: any transparency is unknown.
  EXPECT_EQ(grid::cell_value(img, 0, 0, trinary_yaml(false, grid::MapMode::Scale)), 0);
  EXPECT_EQ(grid::cell_value(img, 1, 0, trinary_yaml(false, grid::MapMode::Scale)), -1);
  // RGB: the mean of the three channels.
  img.channels = 3;
  img.samples = {255, 255, 0, 0, 0, 255};  // mean 170 (occ 0.333: unknown), mean 85 (occ 0.667: occupied)
  EXPECT_EQ(grid::cell_value(img, 0, 0, trinary_yaml()), -1);
  EXPECT_EQ(grid::cell_value(img, 1, 0, trinary_yaml()), 100);
}

TEST(GridImages, PgmVariantsDecodeAlike) {
  const grid::Image p5 = grid::decode_pgm("P5\n# c\n3 2\n255\n\x01\x02\x03\x04\x05\xFF", "a.pgm");
  const grid::Image p2 = grid::decode_pgm("P2 3 2 # comment\n255\n1 2 3\n4 5 255\n", "b.pgm");
  EXPECT_EQ(p5.samples, p2.samples);
  EXPECT_EQ(p5.width, 3);
  EXPECT_EQ(p5.height, 2);
  const grid::Image p16 = grid::decode_pgm(std::string("P5 2 1 65535\n\x01\x00\xFF\xFF", 17), "c.pgm");
  EXPECT_EQ(p16.maxval, 65535);
  EXPECT_EQ(p16.samples, (std::vector<std::uint16_t>{256, 65535}));
  EXPECT_THROW(grid::decode_pgm("P5 3 2 255\n\x01\x02", "t.pgm"), InputError);  // truncated
  EXPECT_THROW(grid::decode_image("P6 1 1 255\n\x01\x02\x03", "t.ppm"), InputError);
  EXPECT_THROW(grid::decode_image("\xFF\xD8\xFF\xE0", "t.jpg"), InputError);
}

TEST(GridImages, PngChannelsDecode) {
  const grid::Image g = grid::decode_png(png_of(2, 1, PNG_FORMAT_GRAY, {254, 0}), "g.png");
  EXPECT_EQ(g.channels, 1);
  EXPECT_EQ(g.samples, (std::vector<std::uint16_t>{254, 0}));
  const grid::Image ga = grid::decode_png(png_of(1, 1, PNG_FORMAT_GA, {254, 10}), "ga.png");
  EXPECT_EQ(ga.channels, 2);
  EXPECT_EQ(ga.samples, (std::vector<std::uint16_t>{254, 10}));
  const grid::Image rgba = grid::decode_png(png_of(1, 1, PNG_FORMAT_RGBA, {1, 2, 3, 4}), "rgba.png");
  EXPECT_EQ(rgba.channels, 4);
  EXPECT_EQ(rgba.samples, (std::vector<std::uint16_t>{1, 2, 3, 4}));
  EXPECT_THROW(grid::decode_png("\x89PNG\r\n\x1a\nxx", "bad.png"), InputError);
}

TEST(GridYaml, FieldsAndRefusals) {
  const grid::MapYaml y = grid::parse_map_yaml(yaml_for("m.pgm", "mode: scale\nextra: 1\n"), "dir/m.yaml");
  EXPECT_EQ(y.image_path, "dir/m.pgm");
  EXPECT_EQ(y.mode, grid::MapMode::Scale);
  EXPECT_EQ(y.warnings.size(), 1u);  // 'extra' is said, not silently dropped
  auto message = [](const std::string& text) {
    try {
      (void)grid::parse_map_yaml(text, "m.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(
      message("resolution: 0.05\n"),
      "m.yaml: no 'image' key (a map_server map YAML needs image, resolution, origin, negate, occupied_thresh and free_thresh)");
  EXPECT_EQ(message(yaml_for("m.pgm", "") + "x: [1,\n"), "m.yaml:8: malformed YAML: end of sequence flow not found");
  EXPECT_EQ(message("image: m.pgm\nresolution: 0\norigin: [0,0,0]\nnegate: 0\noccupied_thresh: 0.6\nfree_thresh: 0.2\n"),
            "m.yaml:2: resolution must be in [1e-09, 1e+06] (metres per pixel), got 0");
  EXPECT_EQ(message("image: m.pgm\nresolution: 1\norigin: [0,0]\nnegate: 0\noccupied_thresh: 0.6\nfree_thresh: 0.2\n"),
            "m.yaml:3: origin must be a list [x, y, yaw] (metres, metres, radians)");
  EXPECT_EQ(message("image: m.pgm\nresolution: 1\norigin: [0,0,0]\nnegate: 0\noccupied_thresh: 1.5\nfree_thresh: 0.2\n"),
            "m.yaml:5: occupied_thresh must be in [0, 1], got 1.5");
  EXPECT_EQ(message("image: m.pgm\nresolution: 1\norigin: [0,0,0]\nnegate: 0\noccupied_thresh: 0.5\nfree_thresh: 0.5\n"),
            "m.yaml:6: free_thresh (0.5) must be below occupied_thresh (0.5)");
  EXPECT_EQ(message("image: a.pgm\nimage: b.pgm\n"), "m.yaml:2: key 'image' given twice");
  EXPECT_TRUE(grid::looks_like_map_yaml("# map\nimage : a.pgm\n"));
  EXPECT_FALSE(grid::looks_like_map_yaml("NAME: x\nTYPE: TSP\n"));
}

// Item 2's property over many random grids (noise, diagonal contacts everywhere), with and
// without speck removal, several tolerances: the polygon is a valid Domain and every sampled
// point inside it lies in a free pixel.
TEST(GridPolygon, RandomGridsAreConservativeAndValid) {
  int imported = 0;
  for (uint64_t seed = 1; seed <= 150; ++seed) {
    std::mt19937_64 rng(seed);
    const int w = 4 + static_cast<int>(rng() % 40), h = 4 + static_cast<int>(rng() % 40);
    grid::OccupancyGrid g = blank_grid(w, h, 0.1);
    const double p_obst = 0.1 + 0.3 * (seed % 4) / 3.0;
    std::uniform_real_distribution<double> u(0, 1);
    for (auto& v : g.value) {
      const double x = u(rng);
      v = x < p_obst ? 100 : (x < p_obst + 0.05 ? -1 : 0);
    }
    grid::GridOptions opt;
    opt.simplify = std::vector<double>{0, 0.1, 0.25, 0.5}[seed % 4];
    opt.min_obstacle_area = (seed % 3 == 0) ? 0.0 : 0.04;
    opt.unknown_free = seed % 5 == 0;
    grid::GridMap m;
    try {
      m = grid::polygon_from_grid(g, opt);
    } catch (const InputError&) {
      continue;  // no free pixel at all
    }
    ++imported;
    geometry::Domain d = domain_of(m);  // throws (fails the test) when invalid
    const auto r = sample_property(m, d, 3000, seed, !opt.unknown_free && *opt.min_obstacle_area == 0);
    EXPECT_EQ(r.violations, 0) << "seed " << seed << ": " << r.violations << " of " << r.inside << " points";
    EXPECT_LE(d.area(), m.report.region_area * (1 + 1e-12)) << "seed " << seed;
  }
  EXPECT_GT(imported, 120);
}

TEST(GridPolygon, SyntheticMapImportsAndPlans) {
  const grid::GridMap m = grid::polygon_from_grid(synthetic_grid(7), {});
  EXPECT_EQ(m.report.specks_removed, 50);
  EXPECT_GT(m.report.pinches, 0);          // the X's diagonal walls touch at corners
  EXPECT_EQ(m.report.free_components, 3);  // main space, the room's island, inside the diamond
  // The island (29 x 29) and the diamond's inside (|dc| + |dr| < 12: 2 x 11 x 12 + 1).
  EXPECT_EQ(m.report.dropped_free_pixels, 29 * 29 + 265);
  const geometry::Domain d = domain_of(m);
  EXPECT_EQ(sample_property(m, d, 40000, 3, false).violations, 0);
  EXPECT_NEAR(d.area() / m.report.region_area, 1.0, 0.03);
  // Plans: cities in the free space, 2 robots, a valid solution (collision-free, all visited).
  io::MapFile f = io::grid_map_file(m, "synthetic.yaml");
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ux(d.min_x(), d.max_x()), uy(d.min_y(), d.max_y());
  while (f.cities.size() < 8) {
    const Point p{ux(rng), uy(rng)};
    if (d.locate(p) == geometry::PointLocation::Inside) f.cities.push_back(p - f.origin);
  }
  const problem::Problem pr = io::problem_from_file(f, {});
  PlanRequest rq;
  rq.robots = 2;
  rq.time_limit = 30;
  const Plan p = plan(pr, rq);
  EXPECT_TRUE(p.validation.ok()) << p.validation.detail;
}

// The synthetic map through the files: PGM and PNG, and the MAP readers' dispatch.
TEST(GridPolygon, SyntheticMapThroughFiles) {
  const grid::OccupancyGrid g = synthetic_grid(7);
  write_temp("synthetic.pgm", pgm_of(g));
  std::vector<unsigned char> grey;
  for (std::int8_t v : g.value) grey.push_back(v == 0 ? 254 : (v < 0 ? 205 : 0));
  write_temp("synthetic.png", png_of(g.width, g.height, PNG_FORMAT_GRAY, grey));
  const io::MapFile a = io::read_map_file(write_temp("a.yaml", yaml_for("synthetic.pgm")));
  const io::MapFile b = io::parse_map_text(yaml_for("synthetic.png"), write_temp("b.txt", ""));  // content decides
  const grid::GridMap direct = grid::polygon_from_grid(g, {});
  EXPECT_EQ(a.format, io::FileFormat::RosGrid);
  EXPECT_TRUE(same_ring(a.border, direct.border));
  EXPECT_TRUE(same_ring(b.border, direct.border));
  EXPECT_EQ(a.holes.size(), direct.holes.size());
  EXPECT_EQ(a.scale, 1.0);
  EXPECT_TRUE(a.cities.empty());
  ASSERT_TRUE(a.grid);
  EXPECT_EQ(a.grid->specks_removed, 50);
  // Metres, and the map's hash covers its image: another image under the same YAML is another map.
  EXPECT_EQ(a.world_unit, "m");
  EXPECT_EQ(a.sha256, text::sha256_hex(yaml_for("synthetic.pgm") + pgm_of(g)));
  grid::OccupancyGrid g2 = g;
  set(g2, 1, 1, g2.at(1, 1) == 0 ? 100 : 0);
  write_temp("synthetic.pgm", pgm_of(g2));
  EXPECT_NE(io::read_map_file(write_temp("a.yaml", yaml_for("synthetic.pgm"))).sha256, a.sha256);
}

TEST(GridPolygon, OptionsSeedUnknownSpecks) {
  const grid::OccupancyGrid g = synthetic_grid(7);
  grid::GridOptions island;
  island.depot = Point{125 * 0.05, (100 - 25) * 0.05};  // inside the walled room
  const grid::GridMap mi = grid::polygon_from_grid(g, island);
  EXPECT_EQ(mi.report.region_pixels, 29 * 29);
  EXPECT_TRUE(mi.holes.empty());
  grid::GridOptions wall;
  wall.depot = Point{110.5 * 0.05, (100 - 20.5) * 0.05};
  EXPECT_THROW((void)grid::polygon_from_grid(g, wall), InputError);
  grid::GridOptions unknown;
  unknown.unknown_free = true;
  EXPECT_EQ(grid::polygon_from_grid(g, unknown).report.region_pixels - grid::polygon_from_grid(g, {}).report.region_pixels,
            30 * 30);
  grid::GridOptions keep;
  keep.min_obstacle_area = 0;
  const grid::GridMap mk = grid::polygon_from_grid(g, keep);
  EXPECT_EQ(mk.report.specks_removed, 0);
  EXPECT_EQ(mk.holes.size(), grid::polygon_from_grid(g, {}).holes.size() + 50);
  EXPECT_EQ(sample_property(mk, domain_of(mk), 20000, 9, true).violations, 0);
  grid::GridOptions none;
  none.simplify = 0;
  EXPECT_EQ(grid::polygon_from_grid(g, none).report.vertices, grid::polygon_from_grid(g, none).report.vertices_traced);
}

// yaw rotates the image about the origin: same area, pixel_of inverts to_map_frame.
TEST(GridPolygon, YawRotates) {
  grid::OccupancyGrid g = synthetic_grid(7);
  const grid::GridMap flat = grid::polygon_from_grid(g, {});
  g.yaw = 0.7;
  g.origin_x = 3;
  g.origin_y = -2;
  const grid::GridMap turned = grid::polygon_from_grid(g, {});
  const geometry::Domain d = domain_of(turned);
  EXPECT_NEAR(d.area(), domain_of(flat).area(), 1e-9);
  EXPECT_EQ(sample_property(turned, d, 20000, 4, false).violations, 0);
  const Point p = grid::to_map_frame(g, 4 * 10.5, 4 * (100 - 20.5));
  EXPECT_EQ(grid::pixel_of(g, p), (std::pair<int, int>{10, 20}));
}

// Both shared ROS maps: valid Domains, conservative, free area within 3 % of the pixels'.
TEST(GridPolygon, SharedRosMaps) {
  for (const std::string name : {"depot", "tb3_sandbox"}) {
    const std::string rel = "ros-maps/" + name + ".yaml";
    if (!polymtsp::testing::have_data(rel)) GTEST_SKIP() << "shared data absent: " << rel;
    const std::string path = polymtsp::testing::data_file(rel);
    std::ifstream in(path);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (bool strict : {false, true}) {
      grid::GridOptions opt;
      if (strict) opt.min_obstacle_area = 0;
      const grid::GridMap m = grid::import_grid_map(text, path, opt);
      const geometry::Domain d = domain_of(m);
      const auto r = sample_property(m, d, 50000, 11, strict);
      EXPECT_GT(r.inside, 1000) << name;
      EXPECT_EQ(r.violations, 0) << name;
      EXPECT_NEAR(d.area() / m.report.region_area, 1.0, 0.03) << name;
      EXPECT_LT(m.report.vertices, m.report.vertices_traced) << name;
    }
  }
}

// Simplification never cuts a corridor to a sliver: a 1-pixel corridor (straight, L, U shaped)
// keeps its full area, i.e. its width of one pixel everywhere.
TEST(GridPolygon, OnePixelCorridorsKeepTheirWidth) {
  grid::OccupancyGrid g = blank_grid(20, 20, 0.1, 100);
  for (int c = 2; c <= 15; ++c) set(g, c, 3, 0);   // along the top
  for (int r = 3; r <= 15; ++r) set(g, 15, r, 0);  // down
  for (int c = 5; c <= 15; ++c) set(g, c, 15, 0);  // back along the bottom
  for (int r = 8; r <= 15; ++r) set(g, 5, r, 0);   // and up again
  long long free = 0;
  for (std::int8_t v : g.value) free += v == 0;
  const grid::GridMap m = grid::polygon_from_grid(g, {});
  EXPECT_LT(m.report.vertices, 40);
  EXPECT_NEAR(domain_of(m).area(), free * 0.01, 1e-9);
}
