// Issue 12 item 3: problems built in memory (Problem::from_polygon, from_points) are the same
// problems as files with the same content, and are refused with the file path's messages, naming
// the fields instead of the file.
#include "polymtsp/problem/problem.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/io/load_problem.hpp"
#include "polymtsp/io/map_file.hpp"
#include "polymtsp/plan.hpp"
#include "polymtsp/problem/problem_input.hpp"
#include "polymtsp/problem/solution.hpp"
#include "polymtsp/solvers/genius/genius.hpp"
#include "polymtsp/solvers/som/som.hpp"
#include "support/brute_force.hpp"

using namespace polymtsp;
using geometry::Point;
using Ring = std::vector<Point>;

namespace {

// A 20 x 12 room with two obstacles (a box and a triangle) and 12 goals around them.
const Ring kBorder = {{0, 0}, {20, 0}, {20, 12}, {0, 12}};
const std::vector<Ring> kHoles = {{{4, 3}, {8, 3}, {8, 9}, {4, 9}}, {{12, 2}, {17, 6}, {12, 10}}};
const std::vector<Point> kCities = {{1, 1},   {2, 6},  {1, 11}, {6, 1},   {6, 11},  {10, 6},
                                    {11, 11}, {14, 1}, {19, 1}, {19, 11}, {14, 11}, {18.5, 6}};

Ring shifted(const Ring& r, Point o) {
  Ring out;
  for (Point p : r) out.push_back(p + o);
  return out;
}
std::vector<Ring> shifted(const std::vector<Ring>& rs, Point o) {
  std::vector<Ring> out;
  for (const Ring& r : rs) out.push_back(shifted(r, o));
  return out;
}

std::string line(Point p) { return fmt::format("{:.17g} {:.17g}\n", p.x, p.y); }

// The polygon and cities as a simple-format file (exact: 17 significant digits).
std::string simple_text(const Ring& border, const std::vector<Ring>& holes, const std::vector<Point>& cities) {
  std::string s = "[SCALE]\n1\n[BORDER]\n";
  for (Point p : border) s += line(p);
  for (const Ring& h : holes) {
    s += "[OBSTACLE]\n";
    for (Point p : h) s += line(p);
  }
  s += "[CITIES]\n";
  for (Point p : cities) s += line(p);
  return s;
}

// The points as a `name EUC_2D m` instance file (node 1 = the first point).
std::string instance_text(const std::vector<Point>& cities) {
  std::string s = "pts EUC_2D 2\n";
  for (size_t i = 0; i < cities.size(); ++i) s += fmt::format("{} ", i + 1) + line(cities[i]);
  return s;
}

// Writes `text` to a temporary file, loads it with io::load_problem and removes it.
problem::Problem load_text(const std::string& text, const std::string& name, const problem::ProblemOptions& opt) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  {
    std::ofstream f(path);
    f << text;
  }
  problem::Problem pr = io::load_problem(path, opt);
  std::filesystem::remove(path);
  return pr;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

std::vector<std::vector<int>> som_tours(const problem::Problem& pr, int k, uint64_t seed) {
  return solvers::som::solve(pr.oracle(), k, pr.scale(), pr.diagonal(), {}, solvers::StopCondition(), seed).tours;
}
std::vector<std::vector<int>> genius_tours(const problem::Problem& pr, int k, uint64_t seed) {
  return solvers::genius::solve(pr.oracle(), k, solvers::genius::genius_fast(), solvers::StopCondition(), seed).tours;
}

// Same depot, same oracle points, bit-identical distances and identical SOM-cc and GENIUS tours.
void expect_same_problem(const problem::Problem& a, const problem::Problem& b) {
  EXPECT_EQ(a.origin().x, b.origin().x);
  EXPECT_EQ(a.origin().y, b.origin().y);
  EXPECT_EQ(a.depot().x, b.depot().x);
  EXPECT_EQ(a.depot().y, b.depot().y);
  EXPECT_EQ(a.depot_input_index(), b.depot_input_index());
  EXPECT_EQ(a.has_map(), b.has_map());
  EXPECT_EQ(a.scale(), b.scale());
  EXPECT_EQ(a.diagonal(), b.diagonal());
  ASSERT_EQ(a.size(), b.size());
  for (int i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.oracle_points()[i].x, b.oracle_points()[i].x);
    EXPECT_EQ(a.oracle_points()[i].y, b.oracle_points()[i].y);
    for (int j = 0; j < a.size(); ++j) EXPECT_EQ(a.oracle().city_distance(i, j), b.oracle().city_distance(i, j)) << i << " " << j;
  }
  for (const uint64_t seed : {1u, 7u}) {
    EXPECT_EQ(som_tours(a, 3, seed), som_tours(b, 3, seed));
    EXPECT_EQ(genius_tours(a, 3, seed), genius_tours(b, 3, seed));
  }
}

}  // namespace

// ProblemOptions::node_queries is asked once, with the goal count (the depot and a fleet's
// terminals are extra cities, not goals); maps whose exact fields fit kExactFieldBytes keep the
// Exact layout whatever it answers.
TEST(FromPolygon, AsksNodeQueriesWithTheGoalCount) {
  for (const bool answer : {false, true}) {
    std::vector<int> asked;
    problem::ProblemOptions opt;
    opt.node_queries = [&](int goals) {
      asked.push_back(goals);
      return answer;
    };
    problem::Fleet fleet;
    fleet.robots.resize(2);
    fleet.robots[0].start = Point{10, 1};  // a terminal: an oracle city that is no goal
    opt.fleet = fleet;
    const problem::Problem pr = problem::Problem::from_polygon(kBorder, kHoles, kCities, opt);
    EXPECT_EQ(asked, std::vector<int>{12});
    EXPECT_EQ(pr.goal_count(), 12);
    EXPECT_EQ(pr.oracle().city_count(), 14);  // depot + 12 goals + the start
    const auto* geo = dynamic_cast<const paths::GeodesicOracle*>(&pr.oracle());
    ASSERT_NE(geo, nullptr);
    EXPECT_EQ(geo->layout(), paths::FieldLayout::Exact);
  }
}

// ProblemOptions::exact_field_limit moves the Exact / Compact / Paths boundary (a caller short of
// memory lowers it; here it brings a small map to the large maps' layouts). Compact and Paths give
// the same city distances; plan() refuses a SOM run on a problem built without node queries and
// plans genius-fast on it.
TEST(FromPolygon, ExactFieldLimitChoosesTheLayout) {
  const problem::Problem exact = problem::Problem::from_polygon(kBorder, kHoles, kCities);
  auto build = [&](bool node_queries, double limit) {
    problem::ProblemOptions opt;
    opt.node_queries = [=](int) { return node_queries; };
    opt.exact_field_limit = limit;
    return problem::Problem::from_polygon(kBorder, kHoles, kCities, opt);
  };
  auto layout = [](const problem::Problem& pr) { return dynamic_cast<const paths::GeodesicOracle&>(pr.oracle()).layout(); };
  EXPECT_EQ(layout(exact), paths::FieldLayout::Exact);
  EXPECT_EQ(layout(build(false, 1e6)), paths::FieldLayout::Exact);  // fits 10^6 bytes
  const problem::Problem compact = build(true, 0), paths_only = build(false, 0);
  EXPECT_EQ(layout(compact), paths::FieldLayout::Compact);
  EXPECT_EQ(layout(paths_only), paths::FieldLayout::Paths);
  for (int i = 0; i < exact.size(); ++i)
    for (int j = 0; j < exact.size(); ++j) {
      EXPECT_EQ(compact.oracle().city_distance(i, j), exact.oracle().city_distance(i, j));
      EXPECT_EQ(paths_only.oracle().city_distance(i, j), exact.oracle().city_distance(i, j));
    }
  PlanRequest rq;
  rq.robots = 2;
  rq.solver = "som-cc";
  EXPECT_EQ(error_of([&] { plan(paths_only, rq); }),
            "solver som-cc asks node queries, but the problem was built without them (ProblemOptions::node_queries, "
            "in Python the solvers= of the Problem, answered false for 12 goals)");
  auto visits_every_goal_once = [](const Plan& p) {
    std::vector<int> seen;
    for (const auto& t : p.tours) seen.insert(seen.end(), t.cities.begin(), t.cities.end());
    std::sort(seen.begin(), seen.end());
    std::vector<int> want(12);
    for (int i = 0; i < 12; ++i) want[i] = i;
    return seen == want;
  };
  EXPECT_TRUE(visits_every_goal_once(plan(compact, rq)));
  rq.solver = "genius-fast";
  const Plan p = plan(paths_only, rq);
  EXPECT_TRUE(visits_every_goal_once(p));
  EXPECT_EQ(p.max_length, plan(exact, rq).max_length);  // the same distances, the same plan
  for (const double bad : {-1.0, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_EQ(error_of([&] { build(true, bad); }), fmt::format("exact_field_limit must be a number of bytes >= 0, got {}", bad));
}

TEST(FromPolygon, TwoHolesTwelvePointsGiveExactDistancesAndAValidPlan) {
  const problem::Problem pr = problem::Problem::from_polygon(kBorder, kHoles, kCities);
  ASSERT_TRUE(pr.has_map());
  EXPECT_EQ(pr.environment()->domain().holes().size(), 2u);
  EXPECT_DOUBLE_EQ(pr.environment()->domain().area(), 240.0 - 24.0 - 20.0);
  EXPECT_EQ(pr.input_cities().size(), kCities.size());
  EXPECT_TRUE(pr.name().empty());
  // Default depot of a map: the center depot, added as an extra oracle city 0.
  EXPECT_FALSE(pr.depot_is_input_city());
  EXPECT_EQ(pr.size(), 13);
  EXPECT_EQ(pr.input_index(0), -1);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(pr.input_index(pr.oracle_index(i)), i);
  // Distances against an independent brute force (all-vertex visibility graph + Dijkstra).
  const auto ref = polymtsp::testing::brute_force_distances(pr.environment()->domain(), pr.oracle_points());
  for (int i = 0; i < pr.size(); ++i)
    for (int j = 0; j < pr.size(); ++j) EXPECT_NEAR(pr.oracle().city_distance(i, j), ref[i][j], 1e-9 * (1 + ref[i][j]));
  // Extent: the free space's box; the diagonal is its length.
  const geometry::BoundingBox box = pr.extent();
  EXPECT_EQ(box.min_x, 0);
  EXPECT_EQ(box.max_x, 20);
  EXPECT_EQ(box.max_y, 12);
  EXPECT_DOUBLE_EQ(pr.diagonal(), std::hypot(20.0, 12.0));
  // A plan on it passes the validator (collision-free, every city once).
  const auto sol = problem::build_solution(pr, som_tours(pr, 3, 1));
  const auto v = problem::validate(pr, sol, 3);
  EXPECT_TRUE(v.ok()) << v.detail;
}

TEST(FromPolygon, SameProblemAsAFileWithTheSameContent) {
  problem::ProblemOptions radius;
  radius.robot_radius = 0.25;
  problem::ProblemOptions depot_city;
  problem::parse_depot("city:4", depot_city);
  // Near 0 and far off (a local frame with a non-zero origin: UTM-like coordinates).
  for (const Point o : {Point{0, 0}, Point{3e9, -5e8}}) {
    for (const problem::ProblemOptions* opt : {&radius, &depot_city}) {
      SCOPED_TRACE(fmt::format("offset ({:g}, {:g}), radius {}", o.x, o.y, opt->robot_radius.value_or(0)));
      const Ring border = shifted(kBorder, o);
      const std::vector<Ring> holes = shifted(kHoles, o);
      const std::vector<Point> cities = shifted(Ring(kCities), o);
      const problem::Problem mem = problem::Problem::from_polygon(border, holes, cities, *opt);
      const problem::Problem file = load_text(simple_text(border, holes, cities), "polymtsp_problem_test.txt", *opt);
      EXPECT_EQ(mem.origin().x != 0, o.x != 0);
      expect_same_problem(mem, file);
    }
  }
}

TEST(FromPoints, EuclideanInstanceIsTheSameAsAnInstanceFile) {
  std::vector<Point> pts;
  for (int i = 0; i < 15; ++i) pts.push_back({std::fmod(37.0 * i, 23.0) + 0.5 * i, std::fmod(11.0 * i * i, 17.0)});
  const problem::Problem pr = problem::Problem::from_points(pts);
  EXPECT_FALSE(pr.has_map());
  EXPECT_EQ(pr.environment(), nullptr);
  // Default depot of an instance: its first point.
  EXPECT_TRUE(pr.depot_is_input_city());
  EXPECT_EQ(pr.depot_input_index(), 0);
  EXPECT_EQ(pr.size(), 15);
  for (int i = 0; i < 15; ++i)
    for (int j = 0; j < 15; ++j)
      EXPECT_DOUBLE_EQ(pr.oracle().city_distance(pr.oracle_index(i), pr.oracle_index(j)), geometry::distance(pts[i], pts[j]));
  geometry::BoundingBox box;
  for (Point p : pts) box.add(p);
  EXPECT_EQ(pr.diagonal(), box.diagonal());
  for (const Point o : {Point{0, 0}, Point{-7e8, 2e9}}) {
    SCOPED_TRACE(fmt::format("offset ({:g}, {:g})", o.x, o.y));
    const std::vector<Point> far = shifted(Ring(pts), o);
    expect_same_problem(problem::Problem::from_points(far),
                        load_text(instance_text(far), "polymtsp_problem_test_points.txt", {}));
  }
  // A Euclidean instance whose points coincide still has a (tiny) size.
  EXPECT_EQ(problem::Problem::from_points({{3, 3}, {3, 3}}).diagonal(), 1e-9);
}

TEST(FromPolygon, FreeSpaceComponentsLargestFirst) {
  // Two rooms joined by a 1-wide door: a robot of radius 0.6 cannot pass it.
  problem::ProblemInput in;
  in.has_map = true;
  in.border = {{0, 0}, {10, 0}, {10, 1.5}, {12, 1.5}, {12, 0}, {15, 0}, {15, 4}, {12, 4}, {12, 2.5}, {10, 2.5}, {10, 4}, {0, 4}};
  const problem::FreeSpace open = problem::free_space(in, 0.2);
  EXPECT_EQ(open.components.size(), 1u);
  const problem::FreeSpace split = problem::free_space(in, 0.6);
  ASSERT_EQ(split.components.size(), 2u);
  EXPECT_GT(split.components[0].area(), split.components[1].area());
  EXPECT_DOUBLE_EQ(split.map.area(), 40.0 + 2.0 + 12.0);
  // A city in the smaller room is not reachable from the center depot (in the larger one).
  EXPECT_EQ(error_of([&] {
              problem::ProblemOptions opt;
              opt.robot_radius = 0.6;
              (void)problem::Problem::from_polygon(in.border, {}, {{2, 2}, {13.5, 2}}, opt);
            }),
            "cities[1] at (13.5, 2) is not reachable from the depot (separate free-space component)");
}

TEST(FromPolygon, BadInputsNameTheFieldWithTheFileMessages) {
  const auto mem = [](const Ring& border, const std::vector<Ring>& holes, const std::vector<Point>& cities,
                      const problem::ProblemOptions& opt = {}) {
    return error_of([&] { (void)problem::Problem::from_polygon(border, holes, cities, opt); });
  };
  const auto file = [](const Ring& border, const std::vector<Ring>& holes, const std::vector<Point>& cities,
                       const problem::ProblemOptions& opt = {}) {
    return error_of([&] { (void)io::problem_from_file(io::parse_map_text(simple_text(border, holes, cities), "t.txt"), opt); });
  };
  // Self-intersecting border (a bow tie, zero signed area) and one with area (GEOS's reason).
  const Ring bowtie = {{0, 0}, {10, 10}, {10, 0}, {0, 10}};
  EXPECT_EQ(mem(bowtie, {}, {{1, 1}}), "invalid map: border intersects itself");
  EXPECT_EQ(file(bowtie, {}, {{1, 1}}), "t.txt: invalid map: border intersects itself");
  const Ring crossed = {{0, 0}, {10, 0}, {10, 10}, {6, -2}, {0, 10}};
  EXPECT_EQ(mem(crossed, {}, {{1, 1}}), "invalid map: self-intersection at (5, 0) on border");
  EXPECT_EQ(file(crossed, {}, {{1, 1}}), "t.txt: invalid map: self-intersection at (5, 0) on border");
  // A self-intersecting second hole is holes[1] (0-based, as the vector), obstacle 2 in a file.
  const std::vector<Ring> bad_hole = {kHoles[0], {{12, 2}, {16, 8}, {16, 2}, {12, 8}}};
  EXPECT_EQ(mem(kBorder, bad_hole, kCities), "invalid map: holes[1] intersects itself");
  EXPECT_EQ(file(kBorder, bad_hole, kCities), "t.txt: invalid map: obstacle 2 intersects itself");
  // A hole outside the border.
  const std::vector<Ring> outside = {kHoles[0], {{30, 2}, {34, 2}, {34, 6}}};
  EXPECT_EQ(mem(kBorder, outside, kCities), "invalid map: hole lies outside shell at (34, 6) on holes[1]");
  EXPECT_EQ(file(kBorder, outside, kCities), "t.txt: invalid map: hole lies outside shell at (34, 6) on obstacle 2");
  // Holes touching each other.
  const std::vector<Ring> touching = {kHoles[0], {{8, 3}, {10, 3}, {10, 5}}};
  EXPECT_EQ(mem(kBorder, touching, {{1, 1}}), "invalid map: holes[0] and holes[1] touch or overlap at (8, 3)");
  // A city in a hole; with a robot radius, within it of a hole.
  std::vector<Point> in_hole = kCities;
  in_hole[5] = {6, 6};
  EXPECT_EQ(mem(kBorder, kHoles, in_hole), "cities[5] at (6, 6) is outside the free space");
  EXPECT_EQ(file(kBorder, kHoles, in_hole), "city 5 at (6, 6) is outside the free space");
  problem::ProblemOptions r;
  r.robot_radius = 0.5;
  in_hole[5] = {8.25, 6};
  EXPECT_EQ(mem(kBorder, kHoles, in_hole, r),
            "cities[5] at (8.25, 6) is inside an obstacle or within the robot radius 0.5 of one");
  EXPECT_EQ(file(kBorder, kHoles, in_hole, r), "city 5 at (8.25, 6) is inside an obstacle or within the robot radius 0.5 of one");
  // Far off, messages give the coordinates as written, not the local frame's.
  const Point o{3e9, 0};
  std::vector<Point> far = shifted(Ring(in_hole), o);
  EXPECT_EQ(mem(shifted(kBorder, o), shifted(kHoles, o), far, r),
            "cities[5] at (3000000008.25, 6) is inside an obstacle or within the robot radius 0.5 of one");
  // The depot city outside the free space.
  problem::ProblemOptions dc;
  problem::parse_depot("city:5", dc);
  in_hole[5] = {6, 6};
  EXPECT_EQ(mem(kBorder, kHoles, in_hole, dc), "depot cities[5] at (6, 6) is outside the free space");
  // No cities.
  EXPECT_EQ(mem(kBorder, kHoles, {}), "cities: empty");
  EXPECT_EQ(error_of([] { (void)problem::Problem::from_points({}); }), "cities: empty");
  // NaN coordinates: a city, a border vertex, a hole vertex.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Point> nan_city = kCities;
  nan_city[3] = {nan, 1};
  EXPECT_EQ(mem(kBorder, kHoles, nan_city), "cities[3] has a non-finite or huge coordinate (nan, 1)");
  EXPECT_EQ(error_of([&] { (void)problem::Problem::from_points(nan_city); }),
            "cities[3] has a non-finite or huge coordinate (nan, 1)");
  Ring nan_border = kBorder;
  nan_border[2].y = nan;
  EXPECT_EQ(mem(nan_border, kHoles, kCities), "border vertex 2 has a non-finite coordinate (20, nan)");
  std::vector<Ring> nan_hole = kHoles;
  nan_hole[1][0].x = nan;
  EXPECT_EQ(mem(kBorder, nan_hole, kCities), "holes[1] vertex 0 has a non-finite coordinate (nan, 2)");
  // Coordinates too spread out for the local frame.
  EXPECT_EQ(error_of([] {
              (void)problem::Problem::from_points({{0, 0}, {2e14, 1}});
            }),
            "the coordinates span 2e+14 map units; at most 1.5e+14 is supported");
}

// Issue 16 item 3: --progress reports every preprocessing stage of a map problem once, in the
// order of PreprocessStage, each in one block from 0 done to total done with non-negative
// times, and the stages cover the preprocessing (little time outside them). Results do not
// depend on the thread count.
TEST(Problem, ProgressReportsEveryStageOnceInOrder) {
  // A 6 x 6 grid of pentagons, cities on free grid corners (scripts/make_large_map.py's shape).
  const int G = 6;
  Ring border{{-1, -1}, {G + 1.0, -1}, {G + 1.0, G + 1.0}, {-1, G + 1.0}};
  std::vector<Ring> holes;
  std::vector<Point> cities;
  for (int i = 0; i < G; ++i)
    for (int j = 0; j < G; ++j) {
      Ring h;
      for (int k = 0; k < 5; ++k) {
        const double a = 2 * M_PI * k / 5 + 0.3 * (i + j), r = 0.2 + 0.03 * ((i * 7 + j * 3 + k) % 7);
        h.push_back({i + 0.5 + r * std::cos(a), j + 0.5 + r * std::sin(a)});
      }
      holes.push_back(h);
    }
  for (int i = 0; i <= G; ++i)
    for (int j = 0; j <= G; j += 2) cities.push_back({static_cast<double>(i), static_cast<double>(j)});
  using Clock = std::chrono::steady_clock;
  std::vector<double> first_city_row;
  for (int threads : {1, 2}) {
    SCOPED_TRACE(threads);
    struct Call {
      paths::PreprocessStage stage;
      int done, total;
      Clock::time_point at;
    };
    std::vector<Call> calls;
    problem::ProblemOptions opt;
    opt.threads = threads;
    opt.progress = [&](paths::PreprocessStage s, int done, int total) { calls.push_back({s, done, total, Clock::now()}); };
    const auto t0 = Clock::now();
    const problem::Problem pr = problem::Problem::from_polygon(border, holes, cities, opt);
    const double total_s = std::chrono::duration<double>(Clock::now() - t0).count();
    // Blocks of consecutive calls of one stage.
    std::vector<paths::PreprocessStage> order;
    double in_stages = 0;
    size_t b = 0;
    while (b < calls.size()) {
      size_t e = b;
      while (e + 1 < calls.size() && calls[e + 1].stage == calls[b].stage) ++e;
      order.push_back(calls[b].stage);
      EXPECT_EQ(calls[b].done, 0) << paths::stage_name(calls[b].stage);
      EXPECT_EQ(calls[e].done, calls[e].total) << paths::stage_name(calls[b].stage);
      for (size_t i = b; i < e; ++i) {
        EXPECT_LE(calls[i].done, calls[i + 1].done);
        EXPECT_LT(calls[i].done, calls[i].total);  // only the block's last call says done
      }
      const double secs = std::chrono::duration<double>(calls[e].at - calls[b].at).count();
      EXPECT_GE(secs, 0.0);
      in_stages += secs;
      b = e + 1;
    }
    // Every stage but ReadMap (the CLI's) exactly once, in the enum's order.
    std::vector<paths::PreprocessStage> want;
    for (int s = static_cast<int>(paths::PreprocessStage::FreeSpace); s <= static_cast<int>(paths::PreprocessStage::FieldChecks);
         ++s)
      want.push_back(static_cast<paths::PreprocessStage>(s));
    EXPECT_EQ(order, want);
    // The stages are disjoint spans inside from_polygon (a lower bound on how much of its time
    // they cover would be a wall-clock ratio, which a loaded machine breaks).
    EXPECT_LE(in_stages, total_s) << "stages cover " << in_stages << " s of " << total_s << " s";
    std::vector<double> row;
    for (int j = 0; j < pr.size(); ++j) row.push_back(pr.oracle().city_distance(1, j));
    if (first_city_row.empty())
      first_city_row = row;
    else
      EXPECT_EQ(row, first_city_row);
  }
}

// Messages that compare two values print as many digits as tell them apart (at least 6).
TEST(Messages, FormatApartTellsCloseValuesApart) {
  EXPECT_EQ(problem::format_apart(19.31370849898476, 19.3137), "19.31371");
  EXPECT_EQ(problem::format_apart(19.3137, 19.31370849898476), "19.3137");
  EXPECT_EQ(problem::format_apart(15.9999999, 16), "15.9999999");
  EXPECT_EQ(problem::format_apart(16, 15.9999999), "16");
  EXPECT_EQ(problem::format_apart(2.0, 3.0), "2");
  EXPECT_EQ(problem::format_apart(1.0, 1.0), "1");
  // Neighbouring doubles need all 17 digits.
  const double x = 0.1, y = std::nextafter(0.1, 1.0);
  EXPECT_NE(problem::format_apart(x, y), problem::format_apart(y, x));
  EXPECT_EQ(std::stod(problem::format_apart(y, x)), y);
}
