// Resource limits (issue 11 items 8, 13, 14): size estimates that refuse up front, the time limit
// honoured inside SOM epochs and GENIUS, the fast lower bound without a map.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/io/load_problem.hpp"
#include "polymtsp/paths/geodesic_oracle.hpp"
#include "polymtsp/problem/problem.hpp"
#include "polymtsp/problem/solution.hpp"
#include "polymtsp/solvers/genius/genius.hpp"
#include "polymtsp/solvers/hgs/hgs_solver.hpp"
#include "polymtsp/solvers/hgs/instance.hpp"
#include "polymtsp/solvers/polish/polish.hpp"
#include "polymtsp/solvers/som/som.hpp"
#include "support/random_domain.hpp"

using namespace polymtsp;
using geometry::Point;

namespace {

std::vector<Point> random_free_points(const geometry::Domain& d, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Point> out;
  while (static_cast<int>(out.size()) < n) {
    const Point p = polymtsp::testing::random_point_in_box(rng, d);
    if (d.locate(p) == geometry::PointLocation::Inside) out.push_back(p);
  }
  return out;
}

std::vector<Point> random_points(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1000);
  std::vector<Point> p(n);
  for (auto& q : p) q = {u(rng), u(rng)};
  return p;
}

// Every city 1..n in exactly one of k tours.
void expect_partition(const std::vector<std::vector<int>>& tours, int n, int k) {
  ASSERT_EQ(static_cast<int>(tours.size()), k);
  std::vector<int> seen(n + 1, 0);
  for (const auto& t : tours)
    for (int c : t) {
      ASSERT_GE(c, 1);
      ASSERT_LE(c, n);
      ++seen[c];
    }
  for (int c = 1; c <= n; ++c) ASSERT_EQ(seen[c], 1) << "city " << c;
}

struct ScopedMemoryLimit {
  explicit ScopedMemoryLimit(const char* mb) { setenv("POLYMTSP_MEMORY_LIMIT_MB", mb, 1); }
  ~ScopedMemoryLimit() { unsetenv("POLYMTSP_MEMORY_LIMIT_MB"); }
};

}  // namespace

// Item 14: sampling every source gives exactly the counts of the real build; the default sample
// stays near them.
TEST(GraphEstimate, ExactWhenEverySourceIsSampledAndCloseOtherwise) {
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(seed);
    const mesh::Environment env(polymtsp::testing::random_domain(seed, 3 + static_cast<int>(seed % 4)));
    const auto cities = random_free_points(env.domain(), 15, seed + 3);
    const paths::GeodesicOracle g(env, cities, 1);
    const paths::GraphEstimate all = paths::estimate_graph(env, cities, 1 << 30);
    EXPECT_EQ(all.sampled, all.sources);
    EXPECT_EQ(all.edges, static_cast<double>(g.stats().edges));
    EXPECT_EQ(all.cones, static_cast<double>(g.stats().cone_entries));
    const paths::GraphEstimate some = paths::estimate_graph(env, cities, 16);
    EXPECT_EQ(some.sampled, std::min(16, some.sources));
    EXPECT_GT(some.edges, 0.5 * all.edges);
    EXPECT_LT(some.edges, 2.0 * all.edges);
    EXPECT_GT(some.cones, 0.5 * all.cones);
    EXPECT_LT(some.cones, 2.0 * all.cones);
  }
}

// Item 14: a map whose distance fields fit but whose visibility graph does not is refused with
// the graph's figure.
TEST(GraphEstimate, ProblemRefusesAGraphAboveTheMemoryLimit) {
  const geometry::Domain d = polymtsp::testing::random_domain(4, 6);
  io::MapFile f;
  f.has_map = true;
  f.border = d.border();
  f.holes = d.holes();
  f.source = "random";
  f.cities = random_free_points(d, 3, 9);
  const mesh::Environment env(polymtsp::testing::random_domain(4, 6));
  const double graph_mb = paths::estimate_graph(env, f.cities).megabytes();
  ASSERT_GT(graph_mb, 0.02);  // the fields: 4 cities x (v + 4) x 12 bytes, far below 0.01 MB
  ScopedMemoryLimit limit("0.01");
  try {
    (void)io::problem_from_file(f, {});
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("problem too large: the visibility graph needs about"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("above the limit of 0.01 MB"), std::string::npos) << e.what();
  }
}

// Item 13: the limit is honoured inside the first epoch (an epoch of 30 000 cities takes seconds);
// the result is still a complete plan.
TEST(SomTimeLimit, StopsInsideTheFirstEpochWithACompletePlan) {
  const int n = 30000, k = 3;
  const paths::EuclideanOracle o(random_points(n + 1, 5));
  const solvers::StopCondition stop(0.2);
  const auto res = solvers::som::solve(o, k, 1.0, 1414.0, {}, stop, 1);
  EXPECT_LT(stop.elapsed(), 0.2 + 1.5);  // generous slack for a loaded machine
  EXPECT_EQ(res.status, solvers::SolveStatus::TimeLimit);
  EXPECT_EQ(res.iterations, 0);
  expect_partition(res.tours, n, k);
}

// Item 13: interrupted at any point, the SOM returns the tours of its last complete epoch: the
// same tours as a run limited to that many epochs.
TEST(SomTimeLimit, ReturnsTheLastCompleteEpoch) {
  const int n = 1500, k = 2;
  const paths::EuclideanOracle o(random_points(n + 1, 6));
  // The smallest limit (doubling) that lets at least one epoch end but not all: on a loaded
  // machine the first try may end inside epoch 1.
  bool checked = false;
  for (double limit = 0.05; limit < 10 && !checked; limit *= 2) {
    const auto timed = solvers::som::solve(o, k, 1.0, 1414.0, {}, solvers::StopCondition(limit), 3);
    expect_partition(timed.tours, n, k);
    if (timed.status != solvers::SolveStatus::TimeLimit || timed.iterations == 0) continue;
    solvers::som::SomParams p;
    p.max_epochs = timed.iterations;
    const auto ref = solvers::som::solve(o, k, 1.0, 1414.0, p, solvers::StopCondition(), 3);
    EXPECT_EQ(ref.tours, timed.tours) << "limit " << limit << ", " << timed.iterations << " epochs";
    checked = true;
  }
  EXPECT_TRUE(checked) << "no limit below 10 s stopped the SOM after a complete epoch";
}

// Item 13: GENIUS polls the limit while building its lists and tours; the plan is complete.
TEST(GeniusTimeLimit, StopsEarlyWithACompletePlan) {
  const int n = 2000, k = 3;
  const paths::EuclideanOracle o(random_points(n + 1, 7));
  for (double limit : {0.01, 0.3}) {
    const solvers::StopCondition stop(limit);
    const auto res = solvers::genius::solve(o, k, solvers::genius::genius_fast(), stop, 1);
    EXPECT_LT(stop.elapsed(), limit + 1.5);
    EXPECT_EQ(res.status, solvers::SolveStatus::TimeLimit);
    expect_partition(res.tours, n, k);
  }
}

// Item 13: GENIUS's n x n matrix is refused up front with its figure.
TEST(GeniusTimeLimit, RefusesAMatrixAboveTheMemoryLimit) {
  const paths::EuclideanOracle o(random_points(1001, 8));
  EXPECT_NEAR(solvers::genius::memory_mb(1001), 1001.0 * 1001 * 12 / (1024 * 1024), 1e-9);
  ScopedMemoryLimit limit("5");
  try {
    (void)solvers::genius::solve(o, 2, solvers::genius::genius_fast(), solvers::StopCondition(), 1);
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "problem too large for GENIUS: its distance matrix and neighbour lists need about 11.5 MB (1001 cities x 1001 "
                 "x 12 bytes), above the limit of 5 MB (set POLYMTSP_MEMORY_LIMIT_MB to change it)");
  }
}

// The memory check sizes the fields in the layout the oracle will build: with exact_field_limit
// lowered to 0 (and no node queries) a refusal counts the Paths layout's bytes per pair, not the
// Exact 12.
TEST(MemoryLimit, FieldCheckFollowsTheExactFieldLimit) {
  const std::vector<Point> border = {{0, 0}, {20, 0}, {20, 12}, {0, 12}};
  const std::vector<std::vector<Point>> holes = {{{4, 3}, {8, 3}, {8, 9}, {4, 9}}};
  const std::vector<Point> cities = {{1, 1}, {2, 6}, {10, 1}, {10, 11}, {15, 6}, {19, 11}};
  ScopedMemoryLimit limit("0.0001");  // 105 bytes: below every layout's fields
  auto refusal = [&](bool node_queries, double exact_limit) {
    problem::ProblemOptions opt;
    opt.node_queries = [=](int) { return node_queries; };
    opt.exact_field_limit = exact_limit;
    try {
      (void)problem::Problem::from_polygon(border, holes, cities, opt);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const int v = 8, n = 7;  // map vertices; the goals and the center depot
  auto per_pair = [&](bool node_queries, double exact_limit) {
    return fmt::format("x {:.0f} bytes)", paths::field_bytes(v, n, node_queries, exact_limit) / (n * (v + n)));
  };
  EXPECT_EQ(per_pair(false, paths::kExactFieldBytes), "x 12 bytes)");
  EXPECT_EQ(per_pair(true, 0), "x 6 bytes)");
  EXPECT_EQ(per_pair(false, 0), "x 4 bytes)");
  for (const auto& [queries, exact_limit] :
       std::vector<std::pair<bool, double>>{{false, paths::kExactFieldBytes}, {true, 0}, {false, 0}}) {
    const std::string got = refusal(queries, exact_limit);
    EXPECT_NE(got.find("problem too large: the distance fields need about "), std::string::npos) << got;
    EXPECT_NE(got.find(fmt::format("({} cities x {} graph nodes {}", n, v + n, per_pair(queries, exact_limit))),
              std::string::npos)
        << got;
  }
}

// A malformed limit is refused, never replaced by the default unnoticed; empty counts as unset.
TEST(MemoryLimit, RefusesAMalformedValueNamingTheVariable) {
  for (const char* bad : {"2G", "abc", "0", "-5", "nan", "inf", "1e999", " "}) {
    SCOPED_TRACE(bad);
    ScopedMemoryLimit limit(bad);
    try {
      (void)problem::memory_limit_mb();
      FAIL() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                std::string("POLYMTSP_MEMORY_LIMIT_MB must be a positive number of megabytes, got '") + bad + "'");
    }
  }
  {
    ScopedMemoryLimit limit("2.5");
    EXPECT_EQ(problem::memory_limit_mb(), 2.5);
  }
  ScopedMemoryLimit empty("");
  EXPECT_GT(problem::memory_limit_mb(), 0.0);  // half the machine's memory
}

// Issue 15 item 4: HGS's float matrix (and the SOM polish, which builds the same matrix) is
// refused up front with its figure, before any distance is computed. 1001 cities + the open-end
// id = 1002 rows of 1002 floats: 3.83 MB against a limit of 2 MB.
TEST(HgsMemory, RefusesAMatrixAboveTheMemoryLimit) {
  const paths::EuclideanOracle o(random_points(1001, 10));
  EXPECT_NEAR(solvers::hgs::Instance::memory_mb(1002), 1002.0 * 1002 * 4 / (1024 * 1024), 1e-9);
  ScopedMemoryLimit limit("2");
  const solvers::StopCondition stop(5.0);  // should the refusal break, the runs end soon and FAIL
  const solvers::Observer none;
  const solvers::SolverContext ctx{o, 1.0, 100.0, 3, 1, stop, none};
  try {
    (void)solvers::hgs::solve(ctx, solvers::hgs::HgsParams{});
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_STREQ(
        e.what(),
        "problem too large for HGS: its distance matrix needs about 3.83 MB (1002 x 1002 x 4 bytes: 1001 cities and the open "
        "end), above the "
        "limit of 2 MB (set POLYMTSP_MEMORY_LIMIT_MB to change it)");
  }
  std::vector<std::vector<int>> tours = solvers::sweep_tours(o, 3);
  const std::vector<std::vector<int>> before = tours;
  try {
    (void)solvers::polish::polish(o, 1.0, 1000, solvers::uniform_fleet(3), 1, stop, tours);
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "problem too large for the polish (parameter polish): its distance matrix needs about 3.83 MB (1002 x 1002 x 4 "
                 "bytes: 1001 cities and the open end), above the limit of 2 MB (set POLYMTSP_MEMORY_LIMIT_MB to change it)");
  }
  EXPECT_EQ(tours, before);  // refused before touching the plan
}

// The fallback sweep: a partition into k non-empty tours, deterministic.
TEST(SweepTours, PartitionIntoNonEmptyTours) {
  for (int k : {1, 2, 7}) {
    const paths::EuclideanOracle o(random_points(50, 9));
    const auto t = solvers::sweep_tours(o, k);
    expect_partition(t, 49, k);
    for (const auto& tour : t) EXPECT_FALSE(tour.empty());
    EXPECT_EQ(t, solvers::sweep_tours(o, k));
  }
}

// Without a map the MST part of the lower bound comes from the Delaunay edges: it equals Prim's
// MST over all pairs, also with duplicate and collinear points.
TEST(LowerBound, DelaunayMstEqualsPrimWithoutAMap) {
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE(seed);
    io::MapFile f;
    f.source = "random";
    f.cities = random_points(200, seed);
    if (seed % 3 == 0)
      for (int i = 0; i < 40; ++i) f.cities[i] = f.cities[i + 40];  // duplicates
    if (seed % 4 == 0)
      for (auto& p : f.cities) p.y = 3.0;  // all collinear: no Delaunay triangle
    const problem::Problem pr = io::problem_from_file(f, {});
    const auto& o = pr.oracle();
    const int m = pr.size();
    std::vector<double> best(m, INFINITY);
    std::vector<char> in(m, 0);
    best[0] = 0;
    double mst = 0, radial = 0;
    for (int it = 0; it < m; ++it) {
      int u = -1;
      for (int v = 0; v < m; ++v)
        if (!in[v] && (u < 0 || best[v] < best[u])) u = v;
      in[u] = 1;
      mst += best[u];
      for (int v = 0; v < m; ++v)
        if (!in[v]) best[v] = std::min(best[v], o.city_distance(u, v));
    }
    for (int c = 1; c < m; ++c) radial = std::max(radial, 2 * o.city_distance(0, c));
    EXPECT_NEAR(problem::lower_bound(pr, 1), std::max(radial, mst), 1e-9 * mst);
  }
}
