// Issue 16 item 2: the optional SOM polish (solvers/polish). Polished plans are valid (every goal
// once, the validator), never have a longer longest route (time) than the unpolished plan of the
// same seed, and every polished route is 2-opt and single-goal or-opt optimal on the exact
// distances, checked by brute force over every move with the oracle's double distances (not with
// the polish's own operators), on a Euclidean instance, a polygon map and a fleet in a polygon.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "polymtsp/io/load_problem.hpp"
#include "polymtsp/plan.hpp"
#include "polymtsp/problem/solution.hpp"
#include "polymtsp/solvers/polish/polish.hpp"
#include "polymtsp/solvers/registry.hpp"

using namespace polymtsp;
using solvers::RobotSpec;

namespace {

// The search compares float copies of the distances (hgs::Instance): a move gaining less than a
// few float roundings of the route's distances may be left; relative to the route's length.
constexpr double kRoundingTolerance = 1e-6;

double route_len(const paths::Oracle& o, const RobotSpec& r, const std::vector<int>& g) { return solvers::route_length(o, r, g); }

// The best gain of any 2-opt of route g (a reversal of goals i+1..j, i = -1 from the start), by
// recomputing the reversed route's length.
double best_two_opt_gain(const paths::Oracle& o, const RobotSpec& r, const std::vector<int>& g) {
  const double len = route_len(o, r, g);
  double best = 0;
  const int n = static_cast<int>(g.size());
  for (int i = -1; i < n - 1; ++i)
    for (int j = i + 1; j < n; ++j) {
      std::vector<int> t = g;
      std::reverse(t.begin() + (i + 1), t.begin() + (j + 1));
      best = std::max(best, len - route_len(o, r, t));
    }
  return best;
}

// The best gain of moving one goal of route g to another position of the same route.
double best_relocate_gain(const paths::Oracle& o, const RobotSpec& r, const std::vector<int>& g) {
  const double len = route_len(o, r, g);
  double best = 0;
  const size_t n = g.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t p = 0; p < n; ++p) {
      std::vector<int> t = g;
      const int x = t[i];
      t.erase(t.begin() + static_cast<long>(i));
      t.insert(t.begin() + static_cast<long>(p), x);
      best = std::max(best, len - route_len(o, r, t));
    }
  return best;
}

void expect_locally_optimal(const paths::Oracle& o, const std::vector<RobotSpec>& fleet,
                            const std::vector<std::vector<int>>& tours, const std::string& what) {
  ASSERT_EQ(fleet.size(), tours.size());
  for (size_t r = 0; r < tours.size(); ++r) {
    const double tol = kRoundingTolerance * std::max(1.0, route_len(o, fleet[r], tours[r]));
    EXPECT_LE(best_two_opt_gain(o, fleet[r], tours[r]), tol) << what << ": route " << r << " has an improving 2-opt";
    EXPECT_LE(best_relocate_gain(o, fleet[r], tours[r]), tol) << what << ": route " << r << " has an improving or-opt";
  }
}

void expect_every_goal_once(const std::vector<std::vector<int>>& tours, int goals) {
  std::multiset<int> seen;
  for (const auto& t : tours) seen.insert(t.begin(), t.end());
  ASSERT_EQ(static_cast<int>(seen.size()), goals);
  for (int g = 1; g <= goals; ++g) EXPECT_EQ(seen.count(g), 1u) << "goal " << g;
}

std::vector<std::vector<int>> tours_of(const Plan& p) {
  std::vector<std::vector<int>> t;
  for (const auto& tour : p.solution.tours) t.push_back(tour.cities);
  return t;
}

Plan run(const Problem& pr, const std::string& solver, int k, uint64_t seed, int polish) {
  PlanRequest rq;
  rq.solver = solver;
  rq.robots = k;
  rq.seed = seed;
  rq.params = {{"polish", polish}};
  return plan(pr, rq);
}

// Polished and unpolished plans of one seed: both valid, the polished one not longer (the
// objective: the longest route time) and locally optimal on the problem's exact distances.
void check_pair(const Problem& pr, const std::string& solver, int k, uint64_t seed, const std::string& what) {
  const Plan raw = run(pr, solver, k, seed, 0), pol = run(pr, solver, k, seed, 1);
  EXPECT_TRUE(raw.validation.ok()) << what << ": " << raw.validation.detail;
  EXPECT_TRUE(pol.validation.ok()) << what << ": " << pol.validation.detail;
  expect_every_goal_once(tours_of(pol), pr.goal_count());
  EXPECT_LE(pol.max_time, raw.max_time + 1e-12 * raw.max_time) << what;
  if (raw.feasible) {
    EXPECT_TRUE(pol.feasible) << what;
  }
  expect_locally_optimal(pr.oracle(), pol.fleet, tours_of(pol), what);
}

Problem random_euclidean(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1000);
  std::vector<geometry::Point> cities(static_cast<size_t>(n));
  for (auto& c : cities) c = {u(rng), u(rng)};
  return Problem::from_points(cities);
}

// Random cities of a 10 x 10 square around the obstacle [4, 6]^2, depot (1, 5), with a fleet:
// one closed tour at the depot, one open route from (9, 9) at speed 2, one from (9, 1) to a fixed
// end (1, 1) at speed 1.5 with a loose battery limit.
Problem fleet_in_polygon(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.2, 9.8);
  std::vector<geometry::Point> cities;
  while (static_cast<int>(cities.size()) < n) {
    const geometry::Point p{u(rng), u(rng)};
    if (p.x > 3.8 && p.x < 6.2 && p.y > 3.8 && p.y < 6.2) continue;
    cities.push_back(p);
  }
  problem::Fleet f;
  f.robots.resize(3);
  f.robots[1].start = geometry::Point{9, 9};
  f.robots[1].end = problem::EndKind::Open;
  f.robots[1].speed = 2;
  f.robots[2].start = geometry::Point{9, 1};
  f.robots[2].end = problem::EndKind::Point;
  f.robots[2].end_point = {1, 1};
  f.robots[2].speed = 1.5;
  f.robots[2].max_length = 60;
  problem::ProblemOptions opt;
  opt.depot = problem::DepotRule::Point;
  opt.depot_point = {1, 5};
  opt.fleet = std::move(f);
  return Problem::from_polygon({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{4, 4}, {6, 4}, {6, 6}, {4, 6}}}, cities, opt);
}

// Proper crossings between non-adjacent straight edges of a route's closed or open polyline.
int self_crossings(const std::vector<geometry::Point>& path) {
  auto orient = [](geometry::Point a, geometry::Point b, geometry::Point c) {
    const double v = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    return (v > 0) - (v < 0);
  };
  int count = 0;
  const size_t m = path.size() < 2 ? 0 : path.size() - 1;
  for (size_t i = 0; i < m; ++i)
    for (size_t j = i + 2; j < m; ++j) {
      if (i == 0 && j == m - 1 && path.front().x == path.back().x && path.front().y == path.back().y) continue;  // adjacent
      const auto a = path[i], b = path[i + 1], c = path[j], d = path[j + 1];
      if (orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0) ++count;
    }
  return count;
}

}  // namespace

TEST(SomPolish, IsAParameterOfBothSomVariantsOffByDefault) {
  for (const std::string name : {"som-cc", "som-nm"}) {
    const solvers::ParamSpec* p = solvers::find_param(solvers::find_solver(name), "polish");
    ASSERT_NE(p, nullptr) << name;
    EXPECT_EQ(p->default_value, 0) << name;
    EXPECT_EQ(p->min, 0);
    EXPECT_EQ(p->max, 1);
  }
}

TEST(SomPolish, EuclideanPlansAreValidNotLongerAndLocallyOptimal) {
  const Problem pr = random_euclidean(61, 7);
  for (uint64_t seed : {1, 2})
    for (int k : {1, 3}) check_pair(pr, "som-cc", k, seed, "euclidean k=" + std::to_string(k) + " seed " + std::to_string(seed));
  check_pair(pr, "som-nm", 2, 1, "euclidean som-nm");
}

TEST(SomPolish, PolishedEuclideanToursDoNotCrossThemselves) {
  // A crossing of two edges of one route can be undone by a 2-opt that shortens it (triangle
  // inequality), so 2-opt optimal routes have none.
  const Problem pr = random_euclidean(80, 11);
  auto crossings = [&](const std::vector<std::vector<int>>& tours) {
    int c = 0;
    for (const auto& t : problem::build_solution(pr, tours).tours) c += self_crossings(t.path);
    return c;
  };
  // Round robin over the ids: zig-zag tours that cross themselves many times.
  std::vector<std::vector<int>> tours(3);
  for (int g = 1; g <= pr.goal_count(); ++g) tours[static_cast<size_t>(g % 3)].push_back(g);
  EXPECT_GT(crossings(tours), 0);
  const solvers::StopCondition stop;
  ASSERT_TRUE(solvers::polish::polish(pr.oracle(), 1, pr.goal_count(), solvers::uniform_fleet(3), 1, stop, tours));
  EXPECT_EQ(crossings(tours), 0);
  EXPECT_EQ(crossings(tours_of(run(pr, "som-cc", 3, 3, 1))), 0);
}

TEST(SomPolish, PolygonMapPlansAreValidNotLongerAndLocallyOptimal) {
  const Problem pr = io::load_problem(std::string(POLYMTSP_SOURCE_DIR) + "/data/warehouse.txt", {});
  check_pair(pr, "som-cc", 3, 1, "warehouse som-cc");
  check_pair(pr, "som-nm", 2, 2, "warehouse som-nm");
}

TEST(SomPolish, FleetPlansAreValidNotLongerAndLocallyOptimal) {
  const Problem pr = fleet_in_polygon(30, 5);
  for (uint64_t seed : {1, 2}) check_pair(pr, "som-cc", 3, seed, "fleet seed " + std::to_string(seed));
  const Plan p = run(pr, "som-cc", 3, 1, 1);
  EXPECT_TRUE(p.fleet[1].open());
  EXPECT_EQ(p.fleet[1].speed, 2);
}

TEST(SomPolish, SameSeedSamePlan) {
  const Problem pr = fleet_in_polygon(30, 6);
  EXPECT_EQ(tours_of(run(pr, "som-cc", 3, 4, 1)), tours_of(run(pr, "som-cc", 3, 4, 1)));
  const Problem eu = random_euclidean(50, 3);
  EXPECT_EQ(tours_of(run(eu, "som-nm", 2, 9, 1)), tours_of(run(eu, "som-nm", 2, 9, 1)));
}

TEST(SomPolish, NeverMakesAFeasiblePlanInfeasibleNorLonger) {
  // Direct call on bad tours (goals in id order, round robin) with a tight limit on robot 0.
  const Problem pr = random_euclidean(41, 21);
  std::vector<RobotSpec> fleet = solvers::uniform_fleet(3);
  std::vector<std::vector<int>> tours(3);
  for (int g = 1; g <= pr.goal_count(); ++g) tours[static_cast<size_t>(g % 3)].push_back(g);
  fleet[0].max_length = solvers::route_length(pr.oracle(), fleet[0], tours[0]);  // exactly at its limit
  auto max_time = [&](const std::vector<std::vector<int>>& t) {
    double m = 0;
    for (size_t r = 0; r < 3; ++r) m = std::max(m, solvers::route_time(pr.oracle(), 1, fleet[r], t[r]));
    return m;
  };
  const double before = max_time(tours);
  const solvers::StopCondition stop;
  EXPECT_TRUE(solvers::polish::polish(pr.oracle(), 1, pr.goal_count(), fleet, 1, stop, tours));
  expect_every_goal_once(tours, pr.goal_count());
  EXPECT_LT(max_time(tours), before);
  EXPECT_LE(solvers::route_length(pr.oracle(), fleet[0], tours[0]), fleet[0].max_length);
  expect_locally_optimal(pr.oracle(), fleet, tours, "direct");
}

TEST(SomPolish, StopsWithinTheTimeLimitWithAValidPlan) {
  const Problem pr = random_euclidean(3000, 5);
  const std::vector<RobotSpec> fleet = solvers::uniform_fleet(2);
  std::vector<std::vector<int>> start(2);
  for (int g = 1; g <= pr.goal_count(); ++g) start[static_cast<size_t>(g % 2)].push_back(g);  // long crossing tours
  {
    std::vector<std::vector<int>> tours = start;
    const solvers::StopCondition spent(0);
    EXPECT_FALSE(solvers::polish::polish(pr.oracle(), 1, pr.goal_count(), fleet, 1, spent, tours));
    EXPECT_EQ(tours, start);
  }
  std::vector<std::vector<int>> tours = start;
  const solvers::StopCondition stop(0.3);
  EXPECT_FALSE(solvers::polish::polish(pr.oracle(), 1, pr.goal_count(), fleet, 1, stop, tours));
  EXPECT_LT(stop.elapsed(), 0.3 + 0.5);  // one matrix row / sweep row / goal scan after the limit
  expect_every_goal_once(tours, pr.goal_count());
}
