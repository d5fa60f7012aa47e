#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <set>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/io/load_problem.hpp"
#include "polymtsp/problem/problem.hpp"
#include "polymtsp/problem/solution.hpp"
#include "polymtsp/solvers/genius/genius.hpp"
#include "polymtsp/solvers/som/som.hpp"
#include "support/data_path.hpp"
#include "support/random_domain.hpp"

using namespace polymtsp;
using namespace polymtsp::geometry;

namespace {

io::MapFile random_map_with_cities(uint64_t seed, int g, int n) {
  const Domain d = polymtsp::testing::random_domain(seed, g);
  io::MapFile f;
  f.has_map = true;
  f.border = d.border();
  f.holes = d.holes();
  f.source = "random";
  std::mt19937_64 rng(seed + 17);
  while (static_cast<int>(f.cities.size()) < n) {
    const Point p = polymtsp::testing::random_point_in_box(rng, d);
    if (d.locate(p) == PointLocation::Inside) f.cities.push_back(p);
  }
  return f;
}

solvers::SolveResult run_som(const problem::Problem& pr, int k, solvers::som::RingLength v, uint64_t seed) {
  solvers::som::SomParams p;
  p.ring_length = v;
  return solvers::som::solve(pr.oracle(), k, pr.scale(), pr.environment() ? pr.diagonal() : 100.0, p, solvers::StopCondition(),
                             seed);
}

}  // namespace

TEST(Som, OutputsPassTheValidatorOnRandomDomains) {
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const problem::Problem pr = io::problem_from_file(random_map_with_cities(seed, 3 + seed % 3, 25), {});
    for (auto v : {solvers::som::RingLength::CityTour, solvers::som::RingLength::NodeNode})
      for (int k : {1, 2, 4}) {
        const auto res = run_som(pr, k, v, seed);
        const auto sol = problem::build_solution(pr, res.tours);
        const auto check = problem::validate(pr, sol, k);
        ASSERT_TRUE(check.ok()) << check.detail;
        EXPECT_GE(sol.max_length(), problem::lower_bound(pr, k) * (1 - 1e-12));
        EXPECT_LE(res.iterations, 180);
      }
  }
}

TEST(Som, DeterministicPerSeed) {
  const problem::Problem pr = io::problem_from_file(random_map_with_cities(5, 4, 40), {});
  for (auto v : {solvers::som::RingLength::CityTour, solvers::som::RingLength::NodeNode}) {
    const auto a = run_som(pr, 3, v, 11), b = run_som(pr, 3, v, 11);
    EXPECT_EQ(a.tours, b.tours);
    EXPECT_EQ(a.iterations, b.iterations);
    bool differs = false;
    for (uint64_t s = 12; s < 20 && !differs; ++s) differs = run_som(pr, 3, v, s).tours != a.tours;
    EXPECT_TRUE(differs) << "the seed has no effect";
  }
}

TEST(Som, RegressionOnShippedWarehouse) {
  // Fixed seeds with their costs (world units), so an unintended change of the algorithm shows.
  problem::ProblemOptions opt;
  const problem::Problem pr = io::load_problem(std::string(POLYMTSP_SOURCE_DIR) + "/data/warehouse.txt", opt);
  const auto cc = problem::build_solution(pr, run_som(pr, 3, solvers::som::RingLength::CityTour, 1).tours);
  const auto nm = problem::build_solution(pr, run_som(pr, 3, solvers::som::RingLength::NodeNode, 1).tours);
  EXPECT_NEAR(cc.max_length(), REGRESSION_WAREHOUSE_CC, 1e-6);
  EXPECT_NEAR(nm.max_length(), REGRESSION_WAREHOUSE_NM, 1e-6);
}

TEST(Som, EuclideanInstanceWithinSanityBarOfBestKnown) {
  if (!polymtsp::testing::have_data("mtsp/mtsp51_3.txt")) GTEST_SKIP() << "shared data not found";
  const problem::Problem pr = io::load_problem(polymtsp::testing::data_file("mtsp/mtsp51_3.txt"), {});
  double best = INFINITY;
  for (uint64_t s = 1; s <= 5; ++s) {
    const auto sol = problem::build_solution(pr, run_som(pr, 3, solvers::som::RingLength::CityTour, s).tours);
    ASSERT_TRUE(problem::validate(pr, sol, 3).ok());
    best = std::min(best, sol.max_length());
  }
  // best-known.csv: mtsp51, m = 3: 159.57. The paper's SOM lands 4-21 % above its reference.
  EXPECT_GE(best, 159.57 * (1 - 1e-9));
  EXPECT_LE(best, 159.57 * 1.25);
}

TEST(Som, BadInputIsRejected) {
  const problem::Problem pr = io::problem_from_file(random_map_with_cities(3, 3, 5), {});
  EXPECT_THROW(run_som(pr, 0, solvers::som::RingLength::CityTour, 1), InputError);
  EXPECT_THROW(run_som(pr, 6, solvers::som::RingLength::CityTour, 1), InputError);
  solvers::som::SomParams p;
  p.mu = 1.5;
  try {
    solvers::som::solve(pr.oracle(), 2, 1.0, 10.0, p, solvers::StopCondition(), 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "SOM parameter mu = 1.5 is outside its limits (0, 1]");
  }
  // Too few nodes for every goal and anchor to win one per epoch (the epoch would run out of
  // nodes to select): refused up front.
  p = {};
  p.nodes_per_city = 0.5;
  try {
    solvers::som::solve(pr.oracle(), 2, 1.0, 10.0, p, solvers::StopCondition(), 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "SOM parameter nodes_per_city = 0.5 gives 3 nodes per ring, 6 in all: fewer than the 7 winners of an epoch (5 "
                 "goals and 2 start/end anchors)");
  }
  p.nodes_per_city = 1.4;  // m = 4 per ring, 8 nodes: enough for 5 goals and 1 anchor per closed ring
  EXPECT_NO_THROW(solvers::som::solve(pr.oracle(), 2, 1.0, 10.0, p, solvers::StopCondition(), 1));
}

TEST(Validator, CatchesEveryDefect) {
  const problem::Problem pr = io::problem_from_file(random_map_with_cities(4, 3, 6), {});
  const auto good = problem::build_solution(pr, {{1, 2, 3}, {4, 5, 6}});
  ASSERT_TRUE(problem::validate(pr, good, 2).ok());
  EXPECT_EQ(problem::validate(pr, good, 3).status, problem::ValidationStatus::WrongTourCount);
  EXPECT_EQ(problem::validate(pr, problem::build_solution(pr, {{1, 2, 3}, {4, 5}}), 2).status,
            problem::ValidationStatus::CityMissing);
  EXPECT_EQ(problem::validate(pr, problem::build_solution(pr, {{1, 2, 3}, {3, 4, 5, 6}}), 2).status,
            problem::ValidationStatus::CityVisitedTwice);
  EXPECT_EQ(problem::validate(pr, problem::build_solution(pr, {{0, 1, 2, 3}, {4, 5, 6}}), 2).status,
            problem::ValidationStatus::BadCity);
  auto bad = good;
  bad.tours[0].length *= 1.01;
  EXPECT_EQ(problem::validate(pr, bad, 2).status, problem::ValidationStatus::LengthMismatch);
  bad = good;
  bad.tours[1].path.pop_back();
  EXPECT_EQ(problem::validate(pr, bad, 2).status, problem::ValidationStatus::PathNotClosed);
  bad = good;
  // Replace a path by straight lines between its cities: in this cluttered domain some segment
  // crosses an obstacle (checked below that one does).
  bool crossing = false;
  for (auto& t : bad.tours) {
    std::vector<Point> straight{pr.depot()};
    for (int c : t.cities) straight.push_back(pr.oracle_points()[c]);
    straight.push_back(pr.depot());
    for (size_t i = 0; i + 1 < straight.size(); ++i) crossing |= !pr.environment()->visible(straight[i], straight[i + 1]);
    double len = 0;
    for (size_t i = 0; i + 1 < straight.size(); ++i) len += distance(straight[i], straight[i + 1]);
    t.path = straight;
    t.length = len * pr.scale();
  }
  if (crossing) {
    EXPECT_EQ(problem::validate(pr, bad, 2).status, problem::ValidationStatus::PathLeavesFreeSpace);
  }
  bad = good;
  bad.tours[0].path.erase(bad.tours[0].path.begin() + 1, bad.tours[0].path.end() - 1);
  EXPECT_EQ(problem::validate(pr, bad, 2).status, problem::ValidationStatus::PathMissesCity);
}

TEST(LowerBound, NeverExceedsABruteForceOptimum) {
  // 6 cities, k = 2: enumerate all assignments and orders; the optimum L must be >= the bound.
  const problem::Problem pr = io::problem_from_file(random_map_with_cities(8, 3, 6), {});
  const auto& o = pr.oracle();
  double best = INFINITY;
  for (int mask = 0; mask < 64; ++mask) {
    std::vector<int> a, b;
    for (int c = 1; c <= 6; ++c) ((mask >> (c - 1)) & 1 ? a : b).push_back(c);
    auto tsp = [&](std::vector<int> v) {
      double m = v.empty() ? 0 : INFINITY;
      std::sort(v.begin(), v.end());
      if (!v.empty()) do {
          double l = o.city_distance(0, v.front()) + o.city_distance(v.back(), 0);
          for (size_t i = 0; i + 1 < v.size(); ++i) l += o.city_distance(v[i], v[i + 1]);
          m = std::min(m, l);
        } while (std::next_permutation(v.begin(), v.end()));
      return m;
    };
    best = std::min(best, std::max(tsp(a), tsp(b)));
  }
  EXPECT_LE(problem::lower_bound(pr, 2), best * pr.scale() + 1e-9);
  EXPECT_GT(problem::lower_bound(pr, 2), 0.3 * best * pr.scale());
}

TEST(Genius, OutputsPassTheValidatorOnRandomDomains) {
  for (uint64_t seed = 20; seed <= 27; ++seed) {
    const problem::Problem pr = io::problem_from_file(random_map_with_cities(seed, 3 + seed % 3, 25), {});
    for (int k : {1, 3}) {
      const auto res = solvers::genius::solve(pr.oracle(), k, solvers::genius::genius_fast(), solvers::StopCondition(), seed);
      const auto sol = problem::build_solution(pr, res.tours);
      const auto check = problem::validate(pr, sol, k);
      ASSERT_TRUE(check.ok()) << check.detail;
      EXPECT_GE(sol.max_length(), problem::lower_bound(pr, k) * (1 - 1e-12));
    }
  }
}

TEST(Problem, HugeProblemsAreRefusedUpFront) {
  setenv("POLYMTSP_MEMORY_LIMIT_MB", "0.01", 1);
  try {
    (void)io::problem_from_file(random_map_with_cities(2, 4, 30), {});
    unsetenv("POLYMTSP_MEMORY_LIMIT_MB");
    FAIL() << "expected a refusal";
  } catch (const InputError& e) {
    unsetenv("POLYMTSP_MEMORY_LIMIT_MB");
    EXPECT_NE(std::string(e.what()).find("problem too large: the distance fields need about"), std::string::npos) << e.what();
  }
}

TEST(Hybrid, SomThenGeniusIsValidAndNeverWorseThanItsSomStart) {
  for (uint64_t seed = 40; seed <= 45; ++seed) {
    const problem::Problem pr = io::problem_from_file(random_map_with_cities(seed, 4, 40), {});
    const int k = 2 + static_cast<int>(seed % 3);
    const auto som = run_som(pr, k, solvers::som::RingLength::CityTour, seed);
    const auto hyb =
        solvers::genius::solve(pr.oracle(), k, solvers::genius::genius_fast(), solvers::StopCondition(), seed, &som.tours);
    const auto s1 = problem::build_solution(pr, som.tours), s2 = problem::build_solution(pr, hyb.tours);
    ASSERT_TRUE(problem::validate(pr, s2, k).ok());
    EXPECT_LE(s2.max_length(), s1.max_length() * (1 + 1e-12));
  }
}

// A phase's stop condition (hgs's seed solver): a share of the time left, the run's cancel flag,
// and no limit when the run has none (iteration budgets stay deterministic).
TEST(StopCondition, ShareOfRestIsAShareOfTheTimeLeft) {
  std::atomic<bool> cancel{false};
  const solvers::StopCondition run(10.0, &cancel);
  const solvers::StopCondition phase = run.share_of_rest(0.3);
  EXPECT_LE(phase.limit(), 3.0);
  EXPECT_GT(phase.limit(), 2.9);
  EXPECT_FALSE(phase.expired());
  cancel = true;
  EXPECT_TRUE(phase.expired());
  EXPECT_TRUE(std::isinf(solvers::StopCondition().share_of_rest(0.3).limit()));
  EXPECT_EQ(solvers::StopCondition(0.0).share_of_rest(0.5).limit(), 0.0);
}
