// Robot clearance (issue 11, items 2 and 3): inflation never loses or shrinks an obstacle, planned
// paths keep the robot radius from the ORIGINAL map, and the validator checks exactly that.
// Distances here are computed by brute force over every original edge, sharing no code with
// src/geometry/clearance.cpp.
#include "polymtsp/geometry/clearance.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <string>

#include "polymtsp/geometry/domain.hpp"
#include "polymtsp/geometry/error.hpp"
#include "polymtsp/io/load_problem.hpp"
#include "polymtsp/io/map_file.hpp"
#include "polymtsp/problem/problem.hpp"
#include "polymtsp/problem/solution.hpp"
#include "polymtsp/solvers/som/som.hpp"
#include "support/data_path.hpp"
#include "support/random_domain.hpp"

using namespace polymtsp;
using namespace polymtsp::geometry;

namespace {

// ---- independent reference: plain floating-point segment geometry ---------------------------

double ref_point_segment(Point p, Point a, Point b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2 : 0.0;
  t = std::max(0.0, std::min(1.0, t));
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

double ref_segment_segment(Point a, Point b, Point c, Point d) {
  auto side = [](Point o, Point p, Point q) { return (p.x - o.x) * (q.y - o.y) - (p.y - o.y) * (q.x - o.x); };
  const double d1 = side(a, b, c), d2 = side(a, b, d), d3 = side(c, d, a), d4 = side(c, d, b);
  if (((d1 < 0 && d2 > 0) || (d1 > 0 && d2 < 0)) && ((d3 < 0 && d4 > 0) || (d3 > 0 && d4 < 0))) return 0.0;
  return std::min(
      {ref_point_segment(a, c, d), ref_point_segment(b, c, d), ref_point_segment(c, a, b), ref_point_segment(d, a, b)});
}

struct Seg {
  Point a, b;
};

std::vector<Seg> ring_edges(const Domain& d) {
  std::vector<Seg> out;
  auto add = [&](const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) out.push_back({r[i], r[(i + 1) % r.size()]});
  };
  add(d.border());
  for (const Ring& h : d.holes()) add(h);
  return out;
}

// Minimum distance from segment a-b to any edge, visiting only edges whose box is within cap.
double ref_clearance(const std::vector<Seg>& edges, Point a, Point b, double cap = std::numeric_limits<double>::infinity()) {
  double best = cap;
  const double x0 = std::min(a.x, b.x), x1 = std::max(a.x, b.x), y0 = std::min(a.y, b.y), y1 = std::max(a.y, b.y);
  for (const Seg& e : edges) {
    const double gx = std::max({0.0, std::min(e.a.x, e.b.x) - x1, x0 - std::max(e.a.x, e.b.x)});
    const double gy = std::max({0.0, std::min(e.a.y, e.b.y) - y1, y0 - std::max(e.a.y, e.b.y)});
    if (std::hypot(gx, gy) >= best) continue;
    best = std::min(best, ref_segment_segment(a, b, e.a, e.b));
  }
  return best;
}

// Smallest distance from any edge of any component to the original boundary (capped at 2r), and
// whether every original obstacle lies outside every component.
struct InflationFacts {
  double min_clearance = std::numeric_limits<double>::infinity();
  bool obstacles_outside = true;
};

InflationFacts inflation_facts(const Domain& original, const std::vector<Domain>& comps, double r) {
  InflationFacts f;
  const auto edges = ring_edges(original);
  for (const Domain& c : comps)
    for (const Seg& s : ring_edges(c)) f.min_clearance = std::min(f.min_clearance, ref_clearance(edges, s.a, s.b, 2 * r));
  for (const Ring& h : original.holes())
    for (const Domain& c : comps) f.obstacles_outside &= c.locate(h.front()) == PointLocation::Outside;
  return f;
}

double min_path_clearance(const Domain& original, const problem::Solution& sol) {
  const auto edges = ring_edges(original);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : sol.tours)
    for (size_t i = 0; i + 1 < t.path.size(); ++i) best = ref_clearance(edges, t.path[i], t.path[i + 1], best);
  return best;
}

// ---- problems -------------------------------------------------------------------------------

const Ring kSquare = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
const Ring kHole = {{4, 4}, {6, 4}, {6, 6}, {4, 6}};

io::MapFile square_with_hole(std::vector<Point> cities) {
  io::MapFile f;
  f.has_map = true;
  f.border = kSquare;
  f.holes = {kHole};
  f.cities = std::move(cities);
  f.source = "square_with_hole";
  return f;
}

// n random cities strictly inside the largest free component for radius r (world units).
void add_cities(io::MapFile& f, double r, int n, uint64_t seed) {
  const Domain d(f.border, f.holes, f.scale);
  const auto comps = d.inflated(r / f.scale);
  std::mt19937_64 rng(seed);
  while (static_cast<int>(f.cities.size()) < n) {
    const Point p = polymtsp::testing::random_point_in_box(rng, d);
    if (comps.front().locate(p) == PointLocation::Inside) f.cities.push_back(p);
  }
}

problem::Solution plan(const problem::Problem& pr, int k, uint64_t seed) {
  const auto& d = *pr.original_domain();
  const double diag = std::hypot(d.max_x() - d.min_x(), d.max_y() - d.min_y());
  const auto res =
      solvers::som::solve(pr.oracle(), k, pr.scale(), diag, solvers::som::SomParams{}, solvers::StopCondition(), seed);
  return problem::build_solution(pr, res.tours);
}

// Plans k tours on f with robot radius r (world units) and checks: the validator accepts them,
// and every path segment keeps distance >= r from the original map (brute force).
void expect_plan_keeps_radius(io::MapFile f, double r, int k, uint64_t seed) {
  problem::ProblemOptions opt;
  opt.robot_radius = r;
  const problem::Problem pr = io::problem_from_file(std::move(f), opt);
  const problem::Solution sol = plan(pr, k, seed);
  const auto v = problem::validate(pr, sol, k);
  EXPECT_TRUE(v.ok()) << v.detail;
  EXPECT_GE(min_path_clearance(*pr.original_domain(), sol) * pr.scale(), r * (1 - 1e-9)) << pr.name() << " r = " << r;
}

// Inflates d by r (map units) and checks conservativeness by brute force.
void expect_conservative(const Domain& d, double r, const std::string& what) {
  const auto comps = d.inflated(r);
  const InflationFacts f = inflation_facts(d, comps, r);
  EXPECT_GE(f.min_clearance, r * (1 - 1e-9)) << what << " r = " << r;
  EXPECT_TRUE(f.obstacles_outside) << what << " r = " << r;
}

}  // namespace

TEST(Clearance, BoundaryIndexDistanceMatchesBruteForce) {
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    const Domain d = polymtsp::testing::random_domain(seed, 4);
    const BoundaryIndex index(d);
    const auto edges = ring_edges(d);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> len(0.0, 0.6);
    for (int i = 0; i < 2000; ++i) {
      const Point a = polymtsp::testing::random_point_in_box(rng, d);
      // Mostly short segments (the index's local case), some across the map.
      const Point b = i % 10 == 0 ? polymtsp::testing::random_point_in_box(rng, d) : Point{a.x + len(rng), a.y - len(rng)};
      const double want = ref_clearance(edges, a, b);
      ASSERT_NEAR(index.distance(a, b, INFINITY), want, 1e-12 * (1 + want)) << seed << " " << i;
      // A cap returns min(distance, cap).
      ASSERT_NEAR(index.distance(a, b, 0.05), std::min(want, 0.05), 1e-12) << seed << " " << i;
    }
  }
}

TEST(Clearance, CheckPathAcceptsTheBoundaryAndRejectsHoles) {
  const Domain d(kSquare, {kHole}, 1.0);
  const BoundaryIndex index(d);
  const double tol = clearance_tolerance(0, d.resolution());
  // r = 0: running along a hole's edge and through its vertices is in closed W.
  EXPECT_TRUE(index.check_path({{1, 1}, {4, 4}, {6, 4}, {9, 1}}, -tol, tol).ok());
  // Properly across the hole; between two hole vertices through its inside; starting in it.
  const auto crosses = index.check_path({{1, 5}, {9, 5}}, -tol, tol);
  EXPECT_EQ(crosses.status, PathCheck::Status::Crosses);
  EXPECT_EQ(crosses.ring, 1);
  const auto diagonal = index.check_path({{1, 1}, {4, 4}, {6, 6}}, -tol, tol);
  EXPECT_EQ(diagonal.status, PathCheck::Status::Outside);
  EXPECT_EQ(diagonal.segment, 1u);
  EXPECT_EQ(index.check_path({{5, 5}}, -tol, tol).status, PathCheck::Status::Outside);
  EXPECT_EQ(index.check_path({{11, 5}, {12, 5}}, -tol, tol).status, PathCheck::Status::Outside);
  // r = 0.5: 0.5 from the corner (4, 4) passes, 0.49 does not; the border counts too.
  const double r = 0.5, t5 = clearance_tolerance(r, d.resolution());
  const double s = 0.5 / std::sqrt(2.0);
  EXPECT_TRUE(index.check_path({{1, 1}, {4 - s, 4 - s}, {1, 2}}, r - t5, t5).ok());
  const auto close = index.check_path({{1, 1}, {4 - 0.98 * s, 4 - 0.98 * s}, {1, 2}}, r - t5, t5);
  EXPECT_EQ(close.status, PathCheck::Status::TooClose);
  EXPECT_NEAR(close.distance, 0.49, 1e-12);
  EXPECT_EQ(close.ring, 1);
  const auto wall = index.check_path({{1, 1}, {9, 0.4}}, r - t5, t5);
  EXPECT_EQ(wall.status, PathCheck::Status::TooClose);
  EXPECT_EQ(wall.ring, 0);
}

TEST(Inflation, RadiusBelowTheMinimumIsZeroAndTheHoleIsKept) {
  // Issue 11 item 2: --robot-radius 1e-17 used to delete the hole (GEOS buffer collapse).
  const Domain d(kSquare, {kHole}, 1.0);
  EXPECT_DOUBLE_EQ(d.magnitude(), 10);
  for (double r : {1e-17, 1e-16, 1e-15, 1e-13, 1e-9, 0.99e-7}) {  // below 1e-8 x magnitude
    const auto comps = d.inflated(r);
    ASSERT_EQ(comps.size(), 1u) << r;
    EXPECT_EQ(comps[0].holes().size(), 1u) << r;
    EXPECT_EQ(comps[0].area(), d.area()) << r;  // treated as 0: W itself
    EXPECT_EQ(d.effective_radius(r), 0.0) << r;
  }
  // From there up, inflation applies, and never loses or shrinks the hole until it merges with
  // the border (gap 4: r >= 2).
  for (double r : {1e-7, 1e-6, 1e-5, 1e-3, 0.1, 0.5, 1.0, 1.9}) {
    EXPECT_EQ(d.effective_radius(r), r);
    const auto comps = d.inflated(r);
    ASSERT_EQ(comps.size(), 1u) << r;
    EXPECT_EQ(comps[0].holes().size(), 1u) << r;
    EXPECT_LT(comps[0].area(), d.area()) << r;
    const InflationFacts f = inflation_facts(d, comps, r);
    EXPECT_GE(f.min_clearance, r * (1 - 1e-9)) << r;
    EXPECT_TRUE(f.obstacles_outside) << r;
  }
  // Merged with the border: not a loss (the hole is outside the free space).
  const auto merged = d.inflated(2.2);
  EXPECT_TRUE(inflation_facts(d, merged, 2.2).obstacles_outside);
}

TEST(Inflation, CheckRefusesALostOrShrunkObstacle) {
  const Domain d(kSquare, {kHole}, 2.0);  // scale 2: messages in world units
  const Ring inner = {{0.5, 0.5}, {9.5, 0.5}, {9.5, 9.5}, {0.5, 9.5}};
  auto error_of = [&](const std::vector<Domain>& fake) {
    try {
      check_inflation(d, fake, 0.5);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // The hole vanished (what GEOS did for r = 1e-16).
  EXPECT_EQ(error_of({Domain(inner, {}, 2.0)}),
            "inflating by robot radius 1 lost obstacle 1: it lies inside the inflated free space");
  // The hole grown by 0.25 only.
  EXPECT_EQ(error_of({Domain(inner, {{{3.75, 3.75}, {6.25, 3.75}, {6.25, 6.25}, {3.75, 6.25}}}, 2.0)}),
            "inflating by robot radius 1 is not conservative: the inflated free space comes within 0.5 of obstacle 1 near "
            "(3.75, 6.25)");
  // A ring of the result inside the original hole.
  EXPECT_EQ(error_of({Domain(inner, {{{4.5, 4.5}, {5.5, 4.5}, {5.5, 5.5}, {4.5, 5.5}}}, 2.0)}),
            "inflating by robot radius 1 lost obstacle 1: the inflated free space extends beyond it");
  // The correct answer passes.
  EXPECT_EQ(error_of(d.inflated(0.5)), "");
}

TEST(Clearance, TinyRadiusPlanAvoidsTheHoleAndTheValidatorChecksTheOriginalMap) {
  problem::ProblemOptions opt;
  opt.robot_radius = 1e-17;
  const problem::Problem pr = io::problem_from_file(square_with_hole({{1, 5}, {9, 5}, {5, 1}, {5, 9}}), opt);
  ASSERT_EQ(pr.environment()->domain().holes().size(), 1u);
  const problem::Solution sol = plan(pr, 1, 1);
  const auto v = problem::validate(pr, sol, 1);
  ASSERT_TRUE(v.ok()) << v.detail;
  // No path point strictly inside the hole: sample every segment densely.
  for (const auto& t : sol.tours)
    for (size_t i = 0; i + 1 < t.path.size(); ++i)
      for (int j = 0; j <= 1000; ++j) {
        const Point p = lerp(t.path[i], t.path[i + 1], j / 1000.0);
        ASSERT_FALSE(p.x > 4 && p.x < 6 && p.y > 4 && p.y < 6) << p.x << " " << p.y;
      }
  // Hand-made paths through the hole: the original-map check (run first) rejects them. (The
  // depot (1, 1) keeps the paths from the depot to the first city clear of the hole.)
  opt.depot = problem::DepotRule::Point;
  opt.depot_point = {1, 1};
  const problem::Problem pr1 = io::problem_from_file(square_with_hole({{1, 5}, {9, 5}, {5, 1}, {5, 9}}), opt);
  auto with_path = [&](std::vector<Point> mid) {
    problem::Solution s = plan(pr1, 1, 1);
    auto& t = s.tours[0];
    t.cities = {1, 2, 3, 4};  // (1, 5), (9, 5), (5, 1), (5, 9)
    t.path = {pr1.depot()};
    t.path.insert(t.path.end(), mid.begin(), mid.end());
    t.path.push_back(pr1.depot());
    double len = 0;
    for (size_t i = 0; i + 1 < t.path.size(); ++i) len += distance(t.path[i], t.path[i + 1]);
    t.length = len * pr1.scale();
    return problem::validate(pr1, s, 1);
  };
  const auto through = with_path({{1, 5}, {9, 5}, {5, 1}, {5, 9}});
  EXPECT_EQ(through.status, problem::ValidationStatus::PathLeavesFreeSpace);
  EXPECT_EQ(through.detail, "tour 0 segment (1, 5)-(9, 5) crosses obstacle 1 of the original map");
  const auto diagonal = with_path({{1, 5}, {4, 4}, {6, 6}, {9, 5}, {5, 1}, {5, 9}});
  EXPECT_EQ(diagonal.status, problem::ValidationStatus::PathLeavesFreeSpace);
  EXPECT_EQ(diagonal.detail, "tour 0 segment (4, 4)-(6, 6) runs outside the free space at obstacle 1 of the original map");
}

TEST(Clearance, ValidatorRejectsPathsCloserThanTheRadius) {
  problem::ProblemOptions opt;
  opt.robot_radius = 0.5;
  opt.depot = problem::DepotRule::Point;
  opt.depot_point = {1, 1};
  const problem::Problem pr = io::problem_from_file(square_with_hole({{1, 5}, {9, 5}, {5, 1}, {5, 9}}), opt);
  auto with_waypoint = [&](Point w) {
    problem::Solution s;
    problem::Tour t;
    t.cities = {1, 4, 2, 3};  // (1, 5), (5, 9), (9, 5), (5, 1)
    t.path = {pr.depot(), {1, 5}, w, {5, 9}, {9, 5}, {5, 1}, pr.depot()};
    double len = 0;
    for (size_t i = 0; i + 1 < t.path.size(); ++i) len += distance(t.path[i], t.path[i + 1]);
    t.length = len * pr.scale();
    t.time = t.length;  // speed 1
    s.tours.push_back(t);
    return problem::validate(pr, s, 1);
  };
  // 0.707 from the hole's corner (4, 6): fine. 0.283: too close (it is outside the hole).
  const auto ok = with_waypoint({3.5, 6.5});
  EXPECT_TRUE(ok.ok()) << ok.detail;
  const auto close = with_waypoint({3.8, 6.2});
  EXPECT_EQ(close.status, problem::ValidationStatus::ClearanceBelowRadius);
  EXPECT_EQ(close.detail.rfind("tour 0 segment (1, 5)-(3.8, 6.2) comes within 0.2828", 0), 0u) << close.detail;
  EXPECT_NE(close.detail.find("of obstacle 1 of the original map (robot radius 0.5)"), std::string::npos) << close.detail;
}

TEST(Clearance, PlansAndInflatedFreeSpaceKeepTheRadiusOnRandomDomains) {
  // Issue 11 item 3: paths came 0.05-0.12 % closer than r around inflated (curved) obstacles.
  for (uint64_t seed = 1; seed <= 6; ++seed)
    for (double r : {0.03, 0.1, 0.16}) {
      const Domain d = polymtsp::testing::random_domain(seed, 3 + seed % 2);
      expect_conservative(d, r, "random domain " + std::to_string(seed));
      io::MapFile f;
      f.has_map = true;
      f.border = d.border();
      f.holes = d.holes();
      f.source = "random";
      add_cities(f, r * 1.02, 12, seed);
      expect_plan_keeps_radius(std::move(f), r, 2, seed);
    }
}

TEST(Clearance, ShippedAndSharedMapsKeepTheRadius) {
  auto check_map = [](const std::string& path, std::vector<double> radii /* world units */) {
    const io::MapFile file = io::read_map_file(path);
    const Domain d(file.border, file.holes, file.scale);
    for (double r : radii) {
      expect_conservative(d, r / file.scale, path);
      io::MapFile f = file;
      f.cities.clear();
      add_cities(f, r * 1.02, 20, 5);
      expect_plan_keeps_radius(std::move(f), r, 3, 5);
    }
  };
  check_map(std::string(POLYMTSP_SOURCE_DIR) + "/data/warehouse.txt", {0.1, 0.3, 0.7});
  if (!polymtsp::testing::have_data("maps/potholes.txt") || !polymtsp::testing::have_data("maps/iron-harvest/2p02.txt"))
    GTEST_SKIP() << "shared data not found in " << polymtsp::testing::data_dir() << ": checked the shipped map only";
  // Issue 11 measured potholes (cm, scale 0.01) at r = 0.1 m and an iron-harvest map at r = 0.5.
  // The smallest radii are 1.5e-8 of the coordinates (2000 cm, 270): just above the radius below
  // which inflation is skipped, where tiny fillets used to break the triangulation.
  check_map(polymtsp::testing::data_file("maps/potholes.txt"), {1.5e-8 * 2000 * 0.01, 0.1, 0.25});
  check_map(polymtsp::testing::data_file("maps/iron-harvest/2p02.txt"), {1.5e-8 * 270, 0.5, 2.0});
}
