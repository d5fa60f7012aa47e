#include "polymtsp/solvers/genius/genius.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <string>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/paths/oracle.hpp"
#include "polymtsp/solvers/genius/geni.hpp"

using namespace polymtsp;
using namespace polymtsp::solvers::genius;

namespace {

std::vector<geometry::Point> random_points(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 100);
  std::vector<geometry::Point> p(n);
  for (auto& q : p) q = {u(rng), u(rng)};
  return p;
}

DistanceMatrix matrix_of(const std::vector<geometry::Point>& p) {
  const int n = static_cast<int>(p.size());
  std::vector<double> d(static_cast<size_t>(n) * n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) d[static_cast<size_t>(i) * n + j] = geometry::distance(p[i], p[j]);
  return DistanceMatrix(n, std::move(d));
}

double brute_force_tsp(const DistanceMatrix& d) {
  std::vector<int> perm(d.size() - 1);
  std::iota(perm.begin(), perm.end(), 1);
  double best = INFINITY;
  do {
    Tour t{0};
    t.insert(t.end(), perm.begin(), perm.end());
    best = std::min(best, tour_length(d, t));
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

bool same_set(Tour a, Tour b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return a == b;
}

}  // namespace

TEST(Geni, InsertionAndRemovalDeltasMatchTheResultingTours) {
  for (uint64_t seed = 1; seed <= 60; ++seed) {
    const int n = 3 + static_cast<int>(seed % 28);
    const auto d = matrix_of(random_points(n, seed));
    for (int p : {1, 3, 5, 14}) {
      const Geni g(d, p);
      std::mt19937_64 rng(seed * 31 + p);
      Tour tour{0};
      for (int v = 1; v < n; ++v) {
        Tour out;
        const double before = tour_length(d, tour);
        const double delta = g.insert(tour, v, &out);
        Tour want = tour;
        want.push_back(v);
        ASSERT_TRUE(same_set(out, want)) << "insertion result is not tour + v";
        ASSERT_NEAR(tour_length(d, out), before + delta, 1e-9 * std::max(1.0, before));
        // GENI is never worse than the cheapest standard insertion (which it includes).
        double cheapest = tour.size() == 1 ? 2 * d(tour[0], v) : INFINITY;
        for (size_t i = 0; i < tour.size() && tour.size() > 1; ++i)
          cheapest =
              std::min(cheapest, d(tour[i], v) + d(v, tour[(i + 1) % tour.size()]) - d(tour[i], tour[(i + 1) % tour.size()]));
        if (tour.size() > 1) {
          ASSERT_LE(delta, cheapest + 1e-9 + (p < static_cast<int>(tour.size()) ? INFINITY : 0.0));
        }
        tour = out;
      }
      for (int r = 0; r < 5 && tour.size() > 1; ++r) {
        const int at = static_cast<int>(rng() % tour.size());
        Tour out;
        const double before = tour_length(d, tour);
        const double delta = g.remove(tour, at, &out);
        Tour want = tour;
        want.erase(want.begin() + at);
        ASSERT_TRUE(same_set(out, want)) << "removal result is not tour - v";
        ASSERT_NEAR(tour_length(d, out), before + delta, 1e-9 * std::max(1.0, before));
        // Unstringing is never worse than plain removal (which it includes).
        const int a = tour[(at + tour.size() - 1) % tour.size()], b = tour[(at + 1) % tour.size()];
        ASSERT_LE(delta, d(a, b) - d(a, tour[at]) - d(tour[at], b) + 1e-9);
      }
    }
  }
}

TEST(Geni, UsNeverLengthensAndReachesTheOptimumOnSmallInstances) {
  int optimal = 0, total = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    const int n = 5 + static_cast<int>(seed % 5);  // 5..9 cities
    const auto d = matrix_of(random_points(n, seed + 500));
    const Geni g(d, n);
    Tour tour{0};
    for (int v = 1; v < n; ++v) {
      Tour out;
      g.insert(tour, v, &out);
      tour = out;
    }
    const double before = tour_length(d, tour);
    const double after = g.unstring_string(tour);
    ASSERT_LE(after, before + 1e-9);
    ASSERT_NEAR(after, tour_length(d, tour), 1e-9);
    const double opt = brute_force_tsp(d);
    ASSERT_GE(after, opt - 1e-9);
    optimal += after <= opt + 1e-9;
    ++total;
  }
  // GENI + US is a heuristic; on these small instances it finds the optimum every time.
  EXPECT_EQ(optimal, total);
}

TEST(Genius, NeverWorseThanItsStartValidAndDeterministic) {
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const auto pts = random_points(40, seed + 900);
    const paths::EuclideanOracle o(pts);
    for (int k : {1, 2, 3, 6}) {
      const auto params = seed % 2 ? genius_fast() : genius_quality();
      const auto a = solve(o, k, params, solvers::StopCondition(), seed);
      const auto b = solve(o, k, params, solvers::StopCondition(), seed);
      ASSERT_EQ(a.tours, b.tours);
      ASSERT_EQ(static_cast<int>(a.tours.size()), k);
      std::vector<int> seen(40, 0);
      double L = 0;
      for (const auto& t : a.tours) {
        double l = 0;
        int prev = 0;
        for (int c : t) {
          ASSERT_TRUE(c >= 1 && c < 40);
          ++seen[c];
          l += o.city_distance(prev, c);
          prev = c;
        }
        l += o.city_distance(prev, 0);
        L = std::max(L, l);
      }
      for (int c = 1; c < 40; ++c) ASSERT_EQ(seen[c], 1) << "city " << c;
      ASSERT_LE(L, a.start_objective + 1e-9);
    }
  }
}

// Unstringing does not depend on the size of the coordinates: a power-of-two scale is exact in
// every distance, so the same tours come out. (It refused improvements below an absolute 1e-12,
// so on a tiny map it kept the tour it was given.)
TEST(Geni, UsTakesTheSameStepsAtPowerOfTwoScales) {
  int improved = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    const auto pts = random_points(30, seed + 700);
    // A poor tour (the input order), which unstringing shortens.
    Tour start(30);
    std::iota(start.begin(), start.end(), 0);
    const DistanceMatrix d = matrix_of(pts);
    Tour base = start;
    const double base_len = Geni(d, 5).unstring_string(base);
    improved += base != start;
    for (double s : {0x1p-60, 0x1p+30}) {
      std::vector<geometry::Point> q = pts;
      for (auto& x : q) x = {x.x * s, x.y * s};
      const DistanceMatrix ds = matrix_of(q);
      Tour t = start;
      const double len = Geni(ds, 5).unstring_string(t);
      EXPECT_EQ(t, base) << "seed " << seed << ", scale " << s;
      EXPECT_EQ(len, base_len * s) << "seed " << seed << ", scale " << s;
    }
  }
  EXPECT_EQ(improved, 10);
}

TEST(Genius, QualityNotWorseThanFastOnAverage) {
  double fast = 0, quality = 0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const paths::EuclideanOracle o(random_points(60, seed + 70));
    auto L = [&](const GeniusParams& p) {
      const auto r = solve(o, 3, p, solvers::StopCondition(), seed);
      double m = 0;
      for (const auto& t : r.tours) {
        double l = 0;
        int prev = 0;
        for (int c : t) l += o.city_distance(prev, c), prev = c;
        m = std::max(m, l + o.city_distance(prev, 0));
      }
      return m;
    };
    fast += L(genius_fast());
    quality += L(genius_quality());
  }
  EXPECT_LE(quality, fast);
}

// The message of the InputError f() throws ("" when it does not).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Genius, BadInput) {
  const paths::EuclideanOracle o(random_points(5, 1));  // the depot and 4 cities
  // k is checked by solvers::check_robots, the one check every solver and caller shares.
  EXPECT_EQ(error_of([&] { solve(o, 0, genius_fast(), solvers::StopCondition(), 1); }), "robots must be >= 1, got 0");
  EXPECT_EQ(error_of([&] { solve(o, 5, genius_fast(), solvers::StopCondition(), 1); }),
            "robots 5 exceeds the number of cities (4)");
  EXPECT_EQ(error_of([&] { solve(o, 4, genius_fast(), solvers::StopCondition(), 1); }), "");  // k = n: one city each
  EXPECT_EQ(error_of([&] { solvers::check_robots(3, 2, "k"); }), "k 3 exceeds the number of cities (2)");
  EXPECT_EQ(error_of([&] { solvers::check_robots(1, 0); }), "the problem has no cities besides the depot");
  GeniusParams bad = genius_fast();
  bad.p = 0;
  EXPECT_THROW(solve(o, 2, bad, solvers::StopCondition(), 1), InputError);
}

// Issue 11 item 12: --p 2147483647 overflowed p + 1 in GENI. A neighbourhood of n cities already
// holds every city, so any larger p (and q) must give exactly the result of p = n (q = k - 1),
// with no overflow (the sanitizer build runs this too); so must a tenure range of [0, INT_MAX].
TEST(Genius, HugeNeighbourhoodsAreClampedToTheCityCount) {
  const int n = 40;
  const paths::EuclideanOracle o(random_points(n + 1, 91));
  const int k = 3;
  GeniusParams all = genius_fast();
  all.p = n;
  all.q = k - 1;
  GeniusParams huge = all;
  huge.p = std::numeric_limits<int>::max();
  huge.q = std::numeric_limits<int>::max();
  const auto a = solve(o, k, all, solvers::StopCondition(), 5);
  const auto b = solve(o, k, huge, solvers::StopCondition(), 5);
  EXPECT_EQ(a.tours, b.tours);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(clamp_neighbourhood(std::numeric_limits<int>::max(), n), n);
  EXPECT_EQ(clamp_neighbourhood(std::numeric_limits<int>::min(), n), 1);
  GeniusParams tenure = genius_fast();
  tenure.tenure_min = 0;
  tenure.tenure_max = std::numeric_limits<int>::max();
  const auto c = solve(o, k, tenure, solvers::StopCondition(), 5);
  std::vector<int> seen(n + 1, 0);
  for (const auto& t : c.tours)
    for (int city : t) ++seen[city];
  for (int city = 1; city <= n; ++city) EXPECT_EQ(seen[city], 1) << city;
}
