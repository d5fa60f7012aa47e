// HGS (issue 15): the exact min-max Split against brute force, every operator's O(1) evaluation
// against the recomputed lengths, optimality on tiny fleet instances, determinism, time limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>
#include <random>

#include "polymtsp/paths/oracle.hpp"
#include "polymtsp/solvers/hgs/fallback.hpp"
#include "polymtsp/solvers/hgs/hgs_solver.hpp"
#include "polymtsp/solvers/hgs/local_search.hpp"
#include "polymtsp/solvers/hgs/moves/moves.hpp"
#include "polymtsp/solvers/hgs/split.hpp"

using namespace polymtsp;
using namespace polymtsp::solvers;
using namespace polymtsp::solvers::hgs;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// `goals` random goals (ids 1..goals) after a depot (id 0), then `extra` terminal points.
paths::EuclideanOracle random_oracle(int goals, int extra, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 100);
  std::vector<geometry::Point> p(static_cast<size_t>(1 + goals + extra));
  for (auto& q : p) q = {u(rng), u(rng)};
  return paths::EuclideanOracle(p);
}

// A mixed fleet on ids goals+1..: starts away from the depot, open and fixed ends, speeds, and
// a battery limit on one robot.
std::vector<RobotSpec> mixed_fleet(int goals, int k) {
  std::vector<RobotSpec> f(static_cast<size_t>(k));
  for (int r = 0; r < k; ++r) {
    RobotSpec& s = f[static_cast<size_t>(r)];
    s.start = r == 0 ? 0 : goals + r;
    s.end = r % 3 == 0 ? s.start : r % 3 == 1 ? kOpenEnd : goals + k;
    s.speed = 1.0 + 0.5 * r;
    s.max_length = r == 1 ? 150.0 : kInf;
  }
  return f;
}

Instance instance_of(const paths::Oracle& o, int goals, std::vector<RobotSpec> fleet, double scale = 1.0) {
  const StopCondition stop;
  return *Instance::build(o, scale, goals, std::move(fleet), 5, 100, stop);
}

double max_cost(const Instance& ins, const std::vector<std::vector<int>>& routes) {
  double m = 0;
  for (int r = 0; r < ins.robots(); ++r) m = std::max(m, ins.cost(r, route_length(ins, r, routes[static_cast<size_t>(r)])));
  return m;
}

// Brute force: every way to cut `tour` into k consecutive (possibly empty) segments.
double best_split(const Instance& ins, const std::vector<int>& tour) {
  const int n = static_cast<int>(tour.size()), k = ins.robots();
  double best = kInf;
  std::vector<int> cut(static_cast<size_t>(k) + 1, 0);
  cut[static_cast<size_t>(k)] = n;
  std::function<void(int)> rec = [&](int r) {
    if (r == k) {
      double m = 0;
      for (int q = 0; q < k; ++q) {
        std::vector<int> seg(tour.begin() + cut[static_cast<size_t>(q)], tour.begin() + cut[static_cast<size_t>(q) + 1]);
        m = std::max(m, ins.cost(q, route_length(ins, q, seg)));
      }
      best = std::min(best, m);
      return;
    }
    for (int c = cut[static_cast<size_t>(r) - 1]; c <= n; ++c) cut[static_cast<size_t>(r)] = c, rec(r + 1);
  };
  rec(1);
  return best;
}

}  // namespace

TEST(HgsSplit, EqualsBruteForceOnRandomPermutations) {
  std::mt19937_64 rng(5);
  int checked = 0;
  for (int n = 1; n <= 10; ++n)
    for (int k = 1; k <= 4; ++k)
      for (bool uniform : {true, false}) {
        const paths::EuclideanOracle o = random_oracle(n, k + 1, 100 * n + k);
        const Instance ins = instance_of(o, n, uniform ? uniform_fleet(k) : mixed_fleet(n, k), uniform ? 1.0 : 0.5);
        Split split(ins);
        for (int trial = 0; trial < 5; ++trial) {
          std::vector<int> tour(static_cast<size_t>(n));
          std::iota(tour.begin(), tour.end(), 1);
          std::shuffle(tour.begin(), tour.end(), rng);
          const auto routes = split.split(tour);
          ASSERT_EQ(routes.size(), static_cast<size_t>(k));
          std::vector<int> joined;
          for (const auto& r : routes) joined.insert(joined.end(), r.begin(), r.end());
          EXPECT_EQ(joined, tour) << "the routes are the tour cut in order";
          const double brute = best_split(ins, tour);
          EXPECT_NEAR(split.bound(), brute, 1e-9 * brute) << "n " << n << " k " << k;
          EXPECT_NEAR(max_cost(ins, routes), brute, 1e-9 * brute) << "n " << n << " k " << k;
          ++checked;
        }
      }
  EXPECT_EQ(checked, 400);
}

namespace {

// Random routes over a mixed fleet (some empty), and a check that a move's evaluation equals
// the lengths recomputed after applying it.
struct MoveCheck {
  paths::EuclideanOracle oracle = random_oracle(30, 5, 9);
  Instance ins = instance_of(oracle, 30, mixed_fleet(30, 4));
  std::mt19937_64 rng{11};

  Routes random_routes() {
    std::vector<int> g(30);
    std::iota(g.begin(), g.end(), 1);
    std::shuffle(g.begin(), g.end(), rng);
    std::vector<std::vector<int>> r(4);
    for (int x : g) r[std::uniform_int_distribution<size_t>(0, 2)(rng)].push_back(x);  // route 3 stays empty
    return Routes(ins, r);
  }
  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

  template <class Move>
  void check(const Routes& s, const Move& m, int a, int b) {
    const Lengths predicted = evaluate(s, m);
    Routes after = s;
    apply(after, m);
    after.finish();
    EXPECT_NEAR(predicted.a, route_length(ins, a, after.route(a)), 1e-9);
    if (b != a) {
      EXPECT_NEAR(predicted.b, route_length(ins, b, after.route(b)), 1e-9);
    }
    int goals = 0;
    for (int r = 0; r < after.count(); ++r) goals += after.size(r);
    EXPECT_EQ(goals, 30);
    check_touched(s, after);
  }

  // A goal is stamped by a move when its route or its unordered pair of route neighbours changed,
  // or that of one of the 3 goals after it; every other goal keeps its stamp.
  static void check_touched(const Routes& before, const Routes& after) {
    auto changed = [&](int g) {
      const int r = after.route_of(g), p = after.pos_of(g), q = before.pos_of(g), rb = before.route_of(g);
      if (r != rb) return true;
      const int a = after.at(r, p - 1), b = after.at(r, p + 1), c = before.at(rb, q - 1), d = before.at(rb, q + 1);
      return !((a == c && b == d) || (a == d && b == c));
    };
    for (int r = 0; r < after.count(); ++r)
      for (int p = 0; p < after.size(r); ++p) {
        bool stamped = false;
        for (int q = p; q <= std::min(p + 3, after.size(r) - 1); ++q) stamped |= changed(after.at(r, q));
        const int g = after.at(r, p);
        if (stamped)
          EXPECT_GT(after.touched(g), before.clock()) << "goal " << g;
        else
          EXPECT_EQ(after.touched(g), before.touched(g)) << "goal " << g;
      }
  }
};

}  // namespace

TEST(HgsMoves, EvaluationEqualsRecomputedLengths) {
  MoveCheck t;
  int checked[6] = {0, 0, 0, 0, 0, 0};
  for (int trial = 0; trial < 400; ++trial) {
    const Routes s = t.random_routes();
    const int a = t.pick(0, 2), b = (a + t.pick(1, 3)) % 4;  // b != a, possibly the empty route
    const int na = s.size(a), nb = s.size(b);
    if (na >= 1) {
      const int c = t.pick(1, std::min(3, na)), i = t.pick(0, na - c);
      t.check(s, Relocate{a, i, c, b, t.pick(-1, nb - 1), t.pick(0, 1) == 1}, a, b), ++checked[0];
      if (nb >= 1) t.check(s, Swap{a, t.pick(0, na - 1), b, t.pick(0, nb - 1)}, a, b), ++checked[1];
    }
    t.check(s, TwoOptStar{a, t.pick(-1, na - 1), b, t.pick(-1, nb - 1)}, a, b), ++checked[2];
    if (na >= 1 && nb >= 1) {
      const int ca = t.pick(1, std::min(3, na)), cb = t.pick(1, std::min(3, nb));
      t.check(s, CrossExchange{a, t.pick(0, na - ca), ca, b, t.pick(0, nb - cb), cb}, a, b), ++checked[5];
    }
    if (na >= 2) {
      const int c = t.pick(1, std::min(3, na - 1)), i = t.pick(0, na - c);
      std::vector<int> js;
      for (int j = -1; j < na; ++j)
        if (j < i - 1 || j > i + c - 1) js.push_back(j);
      if (!js.empty())
        t.check(s, OrOpt{a, i, c, js[static_cast<size_t>(t.pick(0, static_cast<int>(js.size()) - 1))], t.pick(0, 1) == 1}, a, a),
            ++checked[3];
      const int i2 = t.pick(-1, na - 2);
      t.check(s, TwoOpt{a, i2, t.pick(i2 + 1, na - 1)}, a, a), ++checked[4];
    }
  }
  for (int c : checked) EXPECT_GT(c, 100);
}

TEST(HgsInstance, DistancesEqualTheOracleInTheHilbertLayout) {
  const paths::EuclideanOracle o = random_oracle(300, 3, 21);
  const Instance ins = instance_of(o, 300, mixed_fleet(300, 3));
  for (int a = 0; a < o.city_count(); ++a) {
    for (int b = 0; b < o.city_count(); ++b)
      ASSERT_EQ(ins.d(a, b), a == b ? 0.0 : static_cast<double>(static_cast<float>(o.city_distance(a, b)))) << a << " " << b;
    EXPECT_EQ(ins.d(a, ins.open_end()), 0.0);
  }
}

// Local passes (local_passes = 1) stop early only where nothing changed; the closing full pass
// must leave a granular local optimum all the same: a second search with full passes only finds
// nothing to improve. Also never worse than the start.
TEST(HgsLocalSearch, LocalPassesEndAtAGranularLocalOptimum) {
  const paths::EuclideanOracle o = random_oracle(400, 5, 31);
  for (const bool fleet : {false, true}) {
    const Instance ins = fleet ? instance_of(o, 400, mixed_fleet(400, 4)) : instance_of(o, 400, std::vector<RobotSpec>(4));
    for (int local = 0; local <= 1; ++local)
      for (uint64_t seed : {1, 2}) {
        std::mt19937_64 rng(seed);
        std::vector<int> g(400);
        std::iota(g.begin(), g.end(), 1);
        std::shuffle(g.begin(), g.end(), rng);
        std::vector<std::vector<int>> r(4);
        for (size_t i = 0; i < g.size(); ++i) r[i % 4].push_back(g[i]);
        Routes s(ins, r);
        const double start = s.max_cost();
        HgsParams prm;
        prm.local_passes = local;
        const StopCondition stop;
        ASSERT_TRUE(LocalSearch(ins, prm).run(s, rng, stop));
        EXPECT_LE(s.max_cost(), start);
        Routes again = s;
        HgsParams full;
        full.local_passes = 0;
        ASSERT_TRUE(LocalSearch(ins, full).run(again, rng, stop));
        EXPECT_EQ(again.all(), s.all()) << "fleet " << fleet << " local_passes " << local << " seed " << seed;
      }
  }
}

// The repair after a kick (descend_locally) works on a local optimum: a goal moved far away is
// brought back to a lexicographically better solution (longest route, then total), every goal
// stays once, the route data stay consistent, and with nothing changed it changes nothing.
TEST(HgsLocalSearch, LocalDescentRepairsAKickAndLeavesAnOptimumAlone) {
  const paths::EuclideanOracle o = random_oracle(300, 0, 41);
  const Instance ins = instance_of(o, 300, std::vector<RobotSpec>(3));
  std::mt19937_64 rng(5);
  std::vector<int> g(300);
  std::iota(g.begin(), g.end(), 1);
  std::vector<std::vector<int>> r(3);
  for (size_t i = 0; i < g.size(); ++i) r[i % 3].push_back(g[i]);
  Routes best(ins, r);
  HgsParams prm;
  LocalSearch ls(ins, prm);
  const StopCondition stop;
  ASSERT_TRUE(ls.run(best, rng, stop));
  // Stamp goals without changing the plan (a route rewritten, then restored): the work list is
  // not empty, and the descent finds nothing to improve at a local optimum.
  Routes same = best;
  ls.mark_seen(same);
  std::vector<int> reversed = same.route(0);
  std::reverse(reversed.begin() + 1, reversed.end() - 1);
  same.set_route(0, reversed);
  same.set_route(0, best.route(0));
  same.finish();
  ASSERT_FALSE(same.touch_log().empty());
  ASSERT_TRUE(ls.descend_locally(same, stop));
  EXPECT_EQ(same.all(), best.all());
  for (int trial = 0; trial < 30; ++trial) {
    Routes s = best;
    ls.mark_seen(s);
    const int a = trial % 3, b = (trial + 1) % 3;
    std::vector<int> ra = s.route(a), rb = s.route(b);
    const int u = ra[static_cast<size_t>(trial % static_cast<int>(ra.size()))];
    ra.erase(std::find(ra.begin(), ra.end(), u));
    rb.insert(rb.begin() + static_cast<long>(rb.size() / 2), u);  // into the middle of another route
    s.set_route(a, ra);
    s.set_route(b, rb);
    s.finish();
    const double kicked_max = s.max_cost(), kicked_total = s.total_cost();
    ASSERT_TRUE(ls.descend_locally(s, stop));
    EXPECT_TRUE(s.max_cost() < kicked_max - ins.eps() ||
                (s.max_cost() <= kicked_max + ins.eps() && s.total_cost() < kicked_total - ins.eps()))
        << "trial " << trial;
    std::vector<int> seen;
    for (int q = 0; q < s.count(); ++q) {
      seen.insert(seen.end(), s.route(q).begin(), s.route(q).end());
      EXPECT_NEAR(s.length(q), route_length(ins, q, s.route(q)), 1e-9 * s.length(q));
    }
    std::sort(seen.begin(), seen.end());
    EXPECT_EQ(seen, g);
  }
}

namespace {

SolveResult run_hgs(const paths::Oracle& o, int goals, const std::vector<RobotSpec>* fleet, int k, uint64_t seed, HgsParams prm,
                    double limit = kInf) {
  const StopCondition stop(limit);
  const Observer none;
  SolverContext ctx{o, 1.0, 100.0, k, seed, stop, none, goals, fleet};
  return hgs::solve(ctx, prm);
}

double longest_time(const paths::Oracle& o, const std::vector<RobotSpec>& fleet, const SolveResult& res) {
  double m = 0;
  for (size_t r = 0; r < fleet.size(); ++r) m = std::max(m, route_time(o, 1.0, fleet[r], res.tours[r]));
  return m;
}

// Every ordered assignment of the goals to the robots: all permutations, all cuts.
double brute_force_optimum(const paths::Oracle& o, int goals, const std::vector<RobotSpec>& fleet) {
  const Instance ins = instance_of(o, goals, fleet);
  std::vector<int> tour(static_cast<size_t>(goals));
  std::iota(tour.begin(), tour.end(), 1);
  double best = kInf;
  do best = std::min(best, best_split(ins, tour));
  while (std::next_permutation(tour.begin(), tour.end()));
  return best;
}

}  // namespace

TEST(HgsSolver, ReachesTheOptimumOfTinyFleetInstances) {
  HgsParams prm;
  prm.iterations = 100;
  for (uint64_t seed : {1, 2, 3}) {
    const int goals = 7, k = 3;
    const paths::EuclideanOracle o = random_oracle(goals, k + 1, 40 + seed);
    std::vector<RobotSpec> fleet = mixed_fleet(goals, k);
    fleet[1].max_length = kInf;  // the brute force below knows no penalty
    const double opt = brute_force_optimum(o, goals, fleet);
    const SolveResult res = run_hgs(o, goals, &fleet, k, seed, prm);
    ASSERT_EQ(res.tours.size(), static_cast<size_t>(k));
    EXPECT_NEAR(longest_time(o, fleet, res), opt, 1e-6 * opt) << "seed " << seed;
    EXPECT_EQ(res.status, SolveStatus::IterationLimit);
  }
}

// The search does not depend on the size of the coordinates. A power-of-two scale is exact in
// every distance (double and the float matrix alike), so a scale-free search takes the same
// decisions. (Its tolerance had a floor of 1 map unit: at 2^-27 an mtsp51 cycled without end.)
// Without the SOM seed: the paper's SOM stops at an error below delta = 0.001 world units.
TEST(HgsSolver, SamePlanAtPowerOfTwoScales) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0, 100);
  std::vector<geometry::Point> p(41);
  for (auto& q : p) q = {u(rng), u(rng)};
  HgsParams prm;
  prm.iterations = 40;
  prm.seed_solver = "none";
  const SolveResult base = run_hgs(paths::EuclideanOracle(p), 40, nullptr, 3, 5, prm);
  for (double s : {0x1p-27, 0x1p-45, 0x1p+30}) {
    std::vector<geometry::Point> q = p;
    for (auto& x : q) x = {x.x * s, x.y * s};
    // (A time limit far above the run's ~0.1 s, so that a cycling search fails instead of hanging.)
    EXPECT_EQ(run_hgs(paths::EuclideanOracle(q), 40, nullptr, 3, 5, prm, 30.0).tours, base.tours) << "scale " << s;
  }
}

TEST(HgsSolver, SameSeedAndIterationsSamePlan) {
  const paths::EuclideanOracle o = random_oracle(120, 0, 3);
  HgsParams prm;
  prm.iterations = 60;
  const SolveResult a = run_hgs(o, 120, nullptr, 4, 9, prm), b = run_hgs(o, 120, nullptr, 4, 9, prm);
  EXPECT_EQ(a.tours, b.tours);
  EXPECT_EQ(a.iterations, 60);
  const SolveResult c = run_hgs(o, 120, nullptr, 4, 10, prm);
  EXPECT_NE(a.tours, c.tours) << "another seed explores otherwise";
}

TEST(HgsSolver, KicksAreDeterministicPerSeedAndIterations) {
  const paths::EuclideanOracle o = random_oracle(150, 0, 7);
  HgsParams prm;
  prm.iterations = 30;
  prm.kick_rate = 0.3;
  const SolveResult a = run_hgs(o, 150, nullptr, 3, 2, prm), b = run_hgs(o, 150, nullptr, 3, 2, prm);
  EXPECT_EQ(a.tours, b.tours);
  // One educated individual and no offspring: with kicks the result is that individual kicked,
  // which must be strictly better than the individual alone (the kicks are accepted and work).
  HgsParams one;
  one.iterations = 0;
  one.initial = 1;
  one.seed_solver = "none";
  one.kick_rate = 0;
  const SolveResult plain = run_hgs(o, 150, nullptr, 3, 2, one);
  one.kick_rate = 1;
  const SolveResult kicked = run_hgs(o, 150, nullptr, 3, 2, one);
  const std::vector<RobotSpec> uniform(3);
  double total_plain = 0, total_kicked = 0;
  for (int r = 0; r < 3; ++r) {
    total_plain += route_time(o, 1.0, uniform[static_cast<size_t>(r)], plain.tours[static_cast<size_t>(r)]);
    total_kicked += route_time(o, 1.0, uniform[static_cast<size_t>(r)], kicked.tours[static_cast<size_t>(r)]);
  }
  const double a_max = longest_time(o, uniform, kicked), b_max = longest_time(o, uniform, plain);
  EXPECT_TRUE(a_max < b_max - 1e-9 || (a_max <= b_max + 1e-9 && total_kicked < total_plain - 1e-9))
      << "kicked " << a_max << " / " << total_kicked << ", plain " << b_max << " / " << total_plain;
}

TEST(HgsSolver, HonoursATimeLimitAt3000Goals) {
  const paths::EuclideanOracle o = random_oracle(3000, 0, 4);
  const StopCondition clock;
  const SolveResult res = run_hgs(o, 3000, nullptr, 5, 1, HgsParams{}, 2.0);
  const double took = clock.elapsed();
  EXPECT_EQ(res.status, SolveStatus::TimeLimit);
  std::vector<int> seen;
  for (const auto& t : res.tours) seen.insert(seen.end(), t.begin(), t.end());
  std::sort(seen.begin(), seen.end());
  std::vector<int> all(3000);
  std::iota(all.begin(), all.end(), 1);
  EXPECT_EQ(seen, all);
  EXPECT_LT(took, 2.0 * 1.05 + 0.05 + 1.0) << "generous slack for a loaded machine; the benchmark measures the 5 %";
}

TEST(HgsFallback, HilbertIndexIsABijectionOnASmallGrid) {
  // The order-16 curve restricted to the 4 x 4 corner square visits its 16 cells first, each once.
  std::vector<uint64_t> seen;
  for (uint32_t x = 0; x < 4; ++x)
    for (uint32_t y = 0; y < 4; ++y) seen.push_back(hilbert_index(x, y));
  std::sort(seen.begin(), seen.end());
  for (uint64_t i = 0; i < 16; ++i) EXPECT_EQ(seen[i], i);
  // Consecutive cells along the curve are grid neighbours.
  std::vector<std::pair<uint32_t, uint32_t>> at(16);
  for (uint32_t x = 0; x < 4; ++x)
    for (uint32_t y = 0; y < 4; ++y) at[hilbert_index(x, y)] = {x, y};
  for (size_t i = 1; i < 16; ++i)
    EXPECT_EQ(std::abs(int(at[i].first) - int(at[i - 1].first)) + std::abs(int(at[i].second) - int(at[i - 1].second)), 1);
}

TEST(HgsFallback, OutOfTimeBeforeTheMatrixGivesShortBalancedRuns) {
  const int goals = 2000, k = 4;
  const paths::EuclideanOracle o = random_oracle(goals, 0, 21);
  const SolveResult res = run_hgs(o, goals, nullptr, k, 1, HgsParams{}, 0.0);  // expired before the matrix
  EXPECT_EQ(res.status, SolveStatus::TimeLimit);
  ASSERT_EQ(res.tours.size(), static_cast<size_t>(k));
  EXPECT_EQ(res.tours, space_filling_runs(o, goals, k));
  std::vector<int> seen;
  const RobotSpec depot_robot = uniform_fleet(1)[0];
  double longest = 0, id_order_longest = 0;
  for (int r = 0; r < k; ++r) {
    const auto& t = res.tours[static_cast<size_t>(r)];
    seen.insert(seen.end(), t.begin(), t.end());
    longest = std::max(longest, route_time(o, 1.0, depot_robot, t));
    std::vector<int> ids(goals / k);
    std::iota(ids.begin(), ids.end(), 1 + r * (goals / k));
    id_order_longest = std::max(id_order_longest, route_time(o, 1.0, depot_robot, ids));
  }
  std::sort(seen.begin(), seen.end());
  std::vector<int> all(goals);
  std::iota(all.begin(), all.end(), 1);
  EXPECT_EQ(seen, all) << "every goal once";
  // Random points in a 100 x 100 square: a run of 500 goals in id order is ~500 x 52 long; a
  // space-filling tour of all 2000 is ~0.92 sqrt(2000 x 10^4) ~ 4100 (so ~1000 + the way out per run).
  EXPECT_LT(longest, 0.1 * id_order_longest) << longest << " vs id order " << id_order_longest;
}
