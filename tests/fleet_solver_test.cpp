// Issue 14 item 2: every registered solver takes the fleet (per-robot starts, open and fixed
// ends, speeds, length limits). Synthetic Euclidean instances (paths::EuclideanOracle, no
// Problem): oracle id 0 the depot, 1..n the goals, n+1.. the robots' own starts and ends. The
// reference is a brute-force optimum (Held-Karp per robot and subset, then every assignment of
// goals to robots) of the longest route time.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <set>

#include "polymtsp/paths/oracle.hpp"
#include "polymtsp/solvers/genius/genius.hpp"
#include "polymtsp/solvers/registry.hpp"

using namespace polymtsp;
using solvers::kOpenEnd;
using solvers::RobotSpec;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

enum class Form { Uniform, Starts, Open, Fixed, Mixed, Limited };
const char* form_name(Form f) {
  switch (f) {
    case Form::Uniform:
      return "uniform";
    case Form::Starts:
      return "starts";
    case Form::Open:
      return "open";
    case Form::Fixed:
      return "fixed";
    case Form::Mixed:
      return "mixed";
    case Form::Limited:
      return "limited";
  }
  return "?";
}
const Form kForms[] = {Form::Uniform, Form::Starts, Form::Open, Form::Fixed, Form::Mixed, Form::Limited};

struct Instance {
  int n = 0, k = 0;
  double scale = 1;
  std::vector<geometry::Point> points;  // oracle cities: depot, goals, extra anchors
  std::vector<RobotSpec> fleet;
};

// n goals and k robots in a 100 x 100 square; the fleet of form `f` (Limited: Mixed with speeds
// and a length limit of 0.8 x the unlimited optimum's longest route length, scale 2).
Instance make_instance(int n, int k, Form f, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 100);
  Instance in;
  in.n = n;
  in.k = k;
  for (int i = 0; i <= n; ++i) in.points.push_back({u(rng), u(rng)});
  auto extra = [&] {
    in.points.push_back({u(rng), u(rng)});
    return static_cast<int>(in.points.size()) - 1;
  };
  in.fleet = solvers::uniform_fleet(k);
  for (int r = 0; r < k; ++r) {
    RobotSpec& rs = in.fleet[r];
    switch (f) {
      case Form::Uniform:
        break;
      case Form::Starts:
        rs.start = rs.end = extra();
        break;
      case Form::Open:
        rs.start = extra();
        rs.end = kOpenEnd;
        break;
      case Form::Fixed:
        rs.start = extra();
        rs.end = extra();
        break;
      case Form::Mixed:
      case Form::Limited:
        // Robot 0 closed at the depot, 1 open from its own start, 2 to a fixed end; speeds differ.
        if (r % 3 == 1) rs.start = extra(), rs.end = kOpenEnd;
        if (r % 3 == 2) rs.start = extra(), rs.end = extra();
        rs.speed = 1.0 + 0.5 * r;
        break;
    }
  }
  if (f == Form::Limited) in.scale = 2;
  return in;
}

// Shortest route of robot rs through each subset of the goals (bit i: goal i + 1), map units.
std::vector<double> best_routes(const paths::Oracle& o, int n, const RobotSpec& rs) {
  const int full = 1 << n;
  // dp[S][i]: shortest path from the start through S ending at goal i + 1 (i in S).
  std::vector<std::vector<double>> dp(full, std::vector<double>(n, kInf));
  for (int i = 0; i < n; ++i) dp[1 << i][i] = o.city_distance(rs.start, i + 1);
  for (int S = 1; S < full; ++S)
    for (int i = 0; i < n; ++i) {
      if (!(S >> i & 1) || dp[S][i] == kInf) continue;
      for (int j = 0; j < n; ++j)
        if (!(S >> j & 1)) dp[S | 1 << j][j] = std::min(dp[S | 1 << j][j], dp[S][i] + o.city_distance(i + 1, j + 1));
    }
  std::vector<double> best(full, kInf);
  best[0] = rs.open() ? 0.0 : o.city_distance(rs.start, rs.end);
  for (int S = 1; S < full; ++S)
    for (int i = 0; i < n; ++i)
      if (S >> i & 1) best[S] = std::min(best[S], dp[S][i] + (rs.open() ? 0.0 : o.city_distance(i + 1, rs.end)));
  return best;
}

// The optimal longest route time over all assignments of goals to robots (routes over their
// max_length excluded; kInf when nothing is feasible), and the optimum's longest route length.
struct Optimum {
  double time = kInf;
  std::vector<double> lengths;  // per robot, map units
};
Optimum brute_force(const paths::Oracle& o, const Instance& in) {
  std::vector<std::vector<double>> best;
  for (const RobotSpec& rs : in.fleet) best.push_back(best_routes(o, in.n, rs));
  Optimum opt;
  std::vector<int> sets(in.k);
  long combos = 1;
  for (int i = 0; i < in.n; ++i) combos *= in.k;
  for (long a = 0; a < combos; ++a) {
    std::fill(sets.begin(), sets.end(), 0);
    for (long x = a, i = 0; i < in.n; ++i, x /= in.k) sets[x % in.k] |= 1 << i;
    double t = 0;
    for (int r = 0; r < in.k && t < opt.time; ++r) {
      const double l = best[r][sets[r]];
      if (l * in.scale > in.fleet[r].max_length * (1 + 1e-12)) t = kInf;
      t = std::max(t, l * in.scale / in.fleet[r].speed);
    }
    if (t < opt.time) {
      opt.time = t;
      opt.lengths.clear();
      for (int r = 0; r < in.k; ++r) opt.lengths.push_back(best[r][sets[r]]);
    }
  }
  return opt;
}

// Limited form: the robot with the longest route of the unlimited optimum gets a battery of 0.8 x
// that length (world units), the others none: the optimum must change; with k = 1 it is
// infeasible.
void apply_limit(const paths::Oracle& o, Instance& in) {
  const Optimum free = brute_force(o, in);
  const auto longest = std::max_element(free.lengths.begin(), free.lengths.end());
  in.fleet[longest - free.lengths.begin()].max_length = 0.8 * *longest * in.scale;
}

struct SolverRun {
  std::vector<std::vector<int>> tours;
  double time = 0;  // longest route time, recomputed
  bool feasible = true;
};

SolverRun run_solver(const solvers::SolverInfo& s, const paths::Oracle& o, const Instance& in,
                     const std::vector<RobotSpec>* fleet, uint64_t seed, double limit_s = kInf) {
  const solvers::StopCondition stop(limit_s);
  const solvers::Observer none;
  const solvers::SolverContext ctx{o, in.scale, 141.0, in.k, seed, stop, none, in.n, fleet};
  SolverRun run;
  run.tours = s.solve(ctx, solvers::resolve_params(s, nlohmann::json::object())).tours;
  const std::vector<RobotSpec> f = fleet ? *fleet : solvers::uniform_fleet(in.k);
  for (size_t r = 0; r < run.tours.size() && r < f.size(); ++r) {
    run.time = std::max(run.time, solvers::route_time(o, in.scale, f[r], run.tours[r]));
    run.feasible = run.feasible && solvers::route_length(o, f[r], run.tours[r]) * in.scale <= f[r].max_length * (1 + 1e-12);
  }
  return run;
}

// Every goal 1..n exactly once over k routes, no anchor among them.
void expect_goals_once(const SolverRun& run, const Instance& in, const std::string& what) {
  ASSERT_EQ(static_cast<int>(run.tours.size()), in.k) << what;
  std::multiset<int> seen;
  for (const auto& t : run.tours) seen.insert(t.begin(), t.end());
  std::set<int> goals;
  for (int c = 1; c <= in.n; ++c) goals.insert(c);
  EXPECT_EQ(seen.size(), goals.size()) << what;
  EXPECT_EQ(std::set<int>(seen.begin(), seen.end()), goals) << what;
}

Instance instance_for(int seed, Form f, paths::EuclideanOracle** out,
                      std::vector<std::unique_ptr<paths::EuclideanOracle>>& keep) {
  const int n = 5 + seed % 4, k = 1 + (seed / 4) % 3;
  Instance in = make_instance(n, k, f, 1000 + seed);
  keep.push_back(std::make_unique<paths::EuclideanOracle>(in.points));
  *out = keep.back().get();
  if (f == Form::Limited) apply_limit(**out, in);
  return in;
}

}  // namespace

// Every solver on every fleet form: each goal once, and no plan beats the brute-force optimum
// (the recomputed longest route time is >= it; a shorter one means a route skipped its anchors).
TEST(FleetSolvers, EverySolverEveryFormVisitsEachGoalOnceAndRespectsTheOptimum) {
  std::vector<std::unique_ptr<paths::EuclideanOracle>> keep;
  std::map<std::string, int> feasible;  // limited form: plans within the limit, per solver
  int limited_feasible_opt = 0;
  for (Form f : kForms)
    for (int seed = 0; seed < 6; ++seed) {
      paths::EuclideanOracle* o = nullptr;
      const Instance in = instance_for(seed * 2 + 1, f, &o, keep);
      const Optimum opt = brute_force(*o, in);
      if (f == Form::Limited) limited_feasible_opt += opt.time < kInf;
      for (const auto& s : solvers::registry()) {
        const std::string what = s.name + " " + form_name(f) + " seed " + std::to_string(seed);
        const SolverRun run = run_solver(s, *o, in, &in.fleet, 1);
        expect_goals_once(run, in, what);
        if (run.feasible) {
          EXPECT_GE(run.time, opt.time * (1 - 1e-9)) << what;
        }
        if (f == Form::Limited && opt.time < kInf) feasible[s.name] += run.feasible;
      }
    }
  for (const auto& [name, count] : feasible)
    std::printf("%s limited: feasible plan on %d of %d instances with a feasible optimum\n", name.c_str(), count,
                limited_feasible_opt);
}

// The brute-force optimum is reached by GENIUS-quality on most instances: 20 instances per form
// (n 5..8, k 1..3; limited: those with a feasible optimum). Thresholds below the measured counts.
TEST(FleetSolvers, GeniusQualityReachesTheBruteForceOptimumOnMostInstances) {
  const auto& genius = solvers::find_solver("genius-quality");
  std::vector<std::unique_ptr<paths::EuclideanOracle>> keep;
  for (Form f : kForms) {
    int reached = 0, feasible_opt = 0, found_feasible = 0;
    for (int seed = 0; seed < 20; ++seed) {
      paths::EuclideanOracle* o = nullptr;
      const Instance in = instance_for(seed, f, &o, keep);
      const Optimum opt = brute_force(*o, in);
      const SolverRun run = run_solver(genius, *o, in, &in.fleet, 1);
      expect_goals_once(run, in, form_name(f));
      if (opt.time == kInf) continue;
      ++feasible_opt;
      found_feasible += run.feasible;
      reached += run.feasible && run.time <= opt.time * (1 + 1e-9);
    }
    std::printf("genius-quality %s: optimum reached on %d of %d, feasible plan found on %d\n", form_name(f), reached,
                feasible_opt, found_feasible);
    // Measured (seed 1): 20, 19, 18, 17, 19 of 20 without limits; limited 6 of 12 optimal, 12 of
    // 12 feasible (the limit is a penalty in GENIUS's objective, not a constraint of its moves).
    const bool limited = f == Form::Limited;
    EXPECT_GE(reached, feasible_opt * (limited ? 1 : 3) / (limited ? 3 : 4)) << form_name(f);
    EXPECT_GE(found_feasible, feasible_opt * 8 / 10) << form_name(f);
  }
}

// A fleet given as k uniform RobotSpecs is the uniform fleet: same tours as without a fleet
// (the golden plans check that these equal the tours from before fleets existed).
TEST(FleetSolvers, ExplicitUniformFleetEqualsNoFleet) {
  std::vector<std::unique_ptr<paths::EuclideanOracle>> keep;
  for (int seed = 0; seed < 4; ++seed) {
    paths::EuclideanOracle* o = nullptr;
    Instance in = instance_for(seed * 3 + 8, Form::Uniform, &o, keep);
    for (const auto& s : solvers::registry())
      EXPECT_EQ(run_solver(s, *o, in, &in.fleet, 7).tours, run_solver(s, *o, in, nullptr, 7).tours) << s.name;
  }
}

// Starts, open and fixed ends on a larger instance: every solver's routes are recomputed and
// each goal is visited once; an impossible limit still gives a complete (infeasible) plan.
TEST(FleetSolvers, LargerMixedFleetAndImpossibleLimit) {
  Instance in = make_instance(60, 4, Form::Mixed, 5);
  const paths::EuclideanOracle o(in.points);
  for (const auto& s : solvers::registry()) expect_goals_once(run_solver(s, o, in, &in.fleet, 3), in, s.name);
  for (RobotSpec& rs : in.fleet) rs.max_length = 1;  // below any route through a goal
  for (const auto& s : solvers::registry()) {
    const SolverRun run = run_solver(s, o, in, &in.fleet, 3);
    expect_goals_once(run, in, s.name + " impossible limit");
    EXPECT_FALSE(run.feasible) << s.name;
  }
}

// Issue 15 item 2: GENIUS and the hybrid stop within a hard budget with a complete plan, on a
// fleet with open and fixed ends. The benchmark figure (5 % + 50 ms) is in the report; this test
// keeps a generous slack for a loaded machine.
TEST(FleetSolvers, GeniusAndHybridHonourTheTimeLimitWithAFleet) {
  Instance in = make_instance(1500, 3, Form::Mixed, 9);
  const paths::EuclideanOracle o(in.points);
  for (const char* name : {"genius-quality", "som-cc+genius"}) {
    const auto t0 = std::chrono::steady_clock::now();
    const SolverRun run = run_solver(solvers::find_solver(name), o, in, &in.fleet, 1, 0.4);
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    expect_goals_once(run, in, name);
    EXPECT_LT(took, 0.4 + 0.6) << name;
  }
}
