#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "polymtsp/geometry/domain.hpp"
#include "polymtsp/geometry/error.hpp"
#include "polymtsp/geometry/predicates.hpp"

using namespace polymtsp;
using namespace polymtsp::geometry;

namespace {
// Exact orientation for integer coordinates below 2^50 via 128-bit arithmetic.
int exact_orient(long long ax, long long ay, long long bx, long long by, long long cx, long long cy) {
  const __int128 d = static_cast<__int128>(bx - ax) * (cy - ay) - static_cast<__int128>(by - ay) * (cx - ax);
  return d > 0 ? 1 : (d < 0 ? -1 : 0);
}
}  // namespace

TEST(Predicates, OrientationMatchesExactIntegerArithmeticNearDegenerate) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<long long> big(-(1LL << 45), 1LL << 45);
  std::uniform_int_distribution<long long> tiny(-2, 2);
  int degenerate = 0;
  for (int i = 0; i < 200000; ++i) {
    const long long ax = big(rng), ay = big(rng), bx = big(rng), by = big(rng);
    // c on (or within a unit of) the line a-b: the hardest case for floating point.
    const long long t = big(rng) % 1000;
    const long long cx = ax + (bx - ax) / 1000 * t + tiny(rng), cy = ay + (by - ay) / 1000 * t + tiny(rng);
    const int want = exact_orient(ax, ay, bx, by, cx, cy);
    const Orientation got = orientation({double(ax), double(ay)}, {double(bx), double(by)}, {double(cx), double(cy)});
    ASSERT_EQ(static_cast<int>(got), want) << i;
    degenerate += want == 0;
  }
  EXPECT_GT(degenerate, 0);
}

TEST(Predicates, OrientationMatchesExactIntegerArithmeticOnSmallGrids) {
  // Coordinates in [-4, 4] (and scaled by a power of two): most triples have a zero coordinate
  // difference, a zero product or products of opposite signs, the cases the filter decides from
  // its bound alone (orientation() has no separate branch for them).
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<long long> small(-4, 4);
  int seen[3] = {0, 0, 0};
  for (int i = 0; i < 200000; ++i) {
    const long long ax = small(rng), ay = small(rng), bx = small(rng), by = small(rng), cx = small(rng), cy = small(rng);
    const int want = exact_orient(ax, ay, bx, by, cx, cy);
    const double s = std::ldexp(1.0, static_cast<int>(i % 61) - 30);
    const Orientation got = orientation({ax * s, ay * s}, {bx * s, by * s}, {cx * s, cy * s});
    ASSERT_EQ(static_cast<int>(got), want) << i;
    ++seen[want + 1];
  }
  for (int n : seen) EXPECT_GT(n, 10000);
  // Products that underflow: errbound * detsum rounds to 0 with det == 0, where Shewchuk's
  // branches answered CounterClockwise; the exact evaluation decides (the points are on y = x).
  EXPECT_EQ(orientation({1e-155, 1e-155}, {2e-155, 2e-155}, {0, 0}), Orientation::Collinear);
}

TEST(Predicates, ExactFallbackOnFractionalCoordinates) {
  // Coordinates i * 2^-30 are exact doubles; scaling by 2^30 turns the determinant into an integer one.
  std::mt19937_64 rng(9);
  std::uniform_int_distribution<long long> big(-(1LL << 40), 1LL << 40);
  std::uniform_int_distribution<long long> tiny(-1, 1);
  const double s = std::ldexp(1.0, -30);
  for (int i = 0; i < 200000; ++i) {
    const long long ax = big(rng), ay = big(rng), bx = big(rng), by = big(rng), t = big(rng) % 4096;
    const long long cx = ax + (bx - ax) / 4096 * t + tiny(rng), cy = ay + (by - ay) / 4096 * t + tiny(rng);
    const Point a{ax * s, ay * s}, b{bx * s, by * s}, c{cx * s, cy * s};
    const int want = exact_orient(ax, ay, bx, by, cx, cy);
    ASSERT_EQ(static_cast<int>(orientation_exact(a, b, c)), want) << i;
    ASSERT_EQ(static_cast<int>(orientation(a, b, c)), want) << i;
  }
}

TEST(Predicates, PointInConvexAndSegments) {
  const Point sq[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  EXPECT_EQ(point_in_convex(sq, 4, {0.5, 0.5}), PointInConvex::Inside);
  EXPECT_EQ(point_in_convex(sq, 4, {1, 0.5}), PointInConvex::Boundary);
  EXPECT_EQ(point_in_convex(sq, 4, {0, 0}), PointInConvex::Boundary);
  EXPECT_EQ(point_in_convex(sq, 4, {1.0000001, 0.5}), PointInConvex::Outside);
  EXPECT_EQ(segment_relation({0, 0}, {2, 2}, {0, 2}, {2, 0}), SegmentRelation::Crossing);
  EXPECT_EQ(segment_relation({0, 0}, {2, 2}, {1, 1}, {2, 0}), SegmentRelation::Touching);
  EXPECT_EQ(segment_relation({0, 0}, {1, 0}, {2, 0}, {3, 0}), SegmentRelation::Disjoint);
  EXPECT_EQ(segment_relation({0, 0}, {2, 0}, {1, 0}, {3, 0}), SegmentRelation::Touching);
}

TEST(Domain, NormalisesOrientationAndRemovesDuplicatesAndCollinear) {
  // Clockwise border with a duplicate and a collinear vertex; counter-clockwise hole.
  Ring border = {{0, 0}, {0, 10}, {10, 10}, {10, 5}, {10, 0}, {10, 0}, {5, 0}};
  Ring hole = {{4, 4}, {6, 4}, {6, 6}, {4, 6}};
  Domain d(border, {hole}, 0.5);
  EXPECT_GT(signed_area(d.border()), 0);
  EXPECT_LT(signed_area(d.holes()[0]), 0);
  EXPECT_EQ(d.border().size(), 4u);
  EXPECT_EQ(d.cleanup().duplicate_vertices, 1);
  EXPECT_EQ(d.cleanup().collinear_vertices, 2);
  EXPECT_DOUBLE_EQ(d.area(), 100 - 4);
  EXPECT_EQ(d.locate({1, 1}), PointLocation::Inside);
  EXPECT_EQ(d.locate({5, 5}), PointLocation::Outside);
  EXPECT_EQ(d.locate({4, 5}), PointLocation::Boundary);
  EXPECT_EQ(d.locate({11, 5}), PointLocation::Outside);
}

namespace {
std::string error_of(const Ring& border, const std::vector<Ring>& holes) {
  try {
    Domain d(border, holes, 1.0);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
const Ring kSquare = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
}  // namespace

TEST(Domain, ValidationErrorsNameTheDefect) {
  EXPECT_EQ(error_of({{0, 0}, {1, 1}, {0, 0}}, {}), "border has fewer than 3 distinct vertices (3 given)");
  EXPECT_EQ(error_of(kSquare, {{{1, 1}, {2, 2}, {3, 3}}}), "obstacle 1 has zero area (all 3 vertices collinear)");
  EXPECT_EQ(error_of(kSquare, {{{1, 1}, {2, 1}, {1, 1}, {2, 1}}}), "obstacle 1 has fewer than 3 distinct vertices (4 given)");
  EXPECT_EQ(error_of({{0, 0}, {10, 10}, {10, 0}, {0, 10}}, {}), "invalid map: border intersects itself");
  EXPECT_EQ(error_of({{0, 0}, {10, 0}, {10, 10}, {6, 10}, {6, -4}, {4, -4}, {4, 10}, {0, 10}}, {}),
            "invalid map: self-intersection at (4, 0) on border");
  EXPECT_EQ(error_of(kSquare, {{{20, 20}, {22, 20}, {22, 22}}}),
            "invalid map: hole lies outside shell at (22, 22) on obstacle 1");
  EXPECT_EQ(error_of(kSquare, {{{1, 1}, {9, 1}, {9, 9}, {1, 9}}, {{2, 2}, {3, 2}, {3, 3}}}),
            "invalid map: holes are nested at (3, 3) on obstacle 2");
  EXPECT_EQ(error_of(kSquare, {{{1, 1}, {5, 1}, {5, 5}, {1, 5}}, {{5, 5}, {8, 5}, {8, 8}}}),
            "invalid map: obstacle 1 and obstacle 2 touch or overlap at (5, 5)");
  EXPECT_EQ(error_of(kSquare, {{{0, 5}, {3, 4}, {3, 6}}}), "invalid map: border and obstacle 1 touch or overlap at (0, 5)");
  EXPECT_EQ(error_of({{0, 0}, {NAN, 0}, {1, 1}}, {}), "border vertex 1 has a non-finite coordinate (nan, 0)");
  EXPECT_EQ(error_of({{0, 0}, {1e308, 0}, {1, 1}}, {}), "border vertex 1 has a coordinate beyond +-1e15 (1e+308, 0)");
}

TEST(Domain, InflationIsConservativeAndSplitsComponents) {
  // Two rooms joined by a corridor of width 1: radius 0.6 disconnects them.
  Ring border = {{0, 0}, {4, 0}, {4, 1.5}, {6, 1.5}, {6, 0}, {10, 0}, {10, 4}, {6, 4}, {6, 2.5}, {4, 2.5}, {4, 4}, {0, 4}};
  Domain d(border, {}, 1.0);
  EXPECT_EQ(d.inflated(0.3).size(), 1u);
  auto parts = d.inflated(0.6);
  ASSERT_EQ(parts.size(), 2u);
  // Conservative: every vertex of the inflated free space is at distance >= r from the boundary.
  const double r = 0.3;
  const Domain in = d.inflated(r).front();
  const Ring& ib = in.border();
  for (size_t k = 0; k < 2 * ib.size(); ++k) {
    // Vertices and chord midpoints: a chord comes closest to its arc's centre at its midpoint.
    const Point p = k % 2 == 0 ? ib[k / 2] : lerp(ib[k / 2], ib[(k / 2 + 1) % ib.size()], 0.5);
    double best = INFINITY;
    for (size_t i = 0; i < border.size(); ++i) {
      const Point a = border[i], b = border[(i + 1) % border.size()];
      const Point ab = b - a;
      const double t = std::clamp(dot(p - a, ab) / dot(ab, ab), 0.0, 1.0);
      best = std::min(best, distance(p, lerp(a, b, t)));
    }
    EXPECT_GE(best, r * (1 - 1e-12));
  }
  try {
    (void)d.inflated(5.0);
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "robot radius 5 leaves no free space");
  }
}

// The one conversion between rings and GEOS (geos_context.hpp): GEOS rings repeat their first
// vertex, ours do not; a round trip gives the ring back exactly, holes included.
TEST(Geos, RingConversionAddsAndDropsTheClosingVertexOnly) {
  const Ring border = {{0, 0}, {10, 0}, {10, 10}, {0.1, 10}};
  const std::vector<Ring> holes = {{{2, 2}, {2, 4}, {4, 4}}, {{6, 6}, {6, 8}, {8, 8}, {8, 6.5}}};
  GEOSContextHandle_t h = geos_context();
  const GeosGeom poly = polygon_to_geos(border, holes);
  ASSERT_TRUE(poly);
  EXPECT_EQ(GEOSGetNumCoordinates_r(h, poly.get()), static_cast<int>(border.size() + holes[0].size() + holes[1].size() + 3));
  auto same = [](const Ring& a, const Ring& b) {
    return a.size() == b.size() &&
           std::equal(a.begin(), a.end(), b.begin(), [](Point p, Point q) { return same_coordinates(p, q); });
  };
  EXPECT_TRUE(same(ring_from_geos(GEOSGetExteriorRing_r(h, poly.get())), border));
  ASSERT_EQ(GEOSGetNumInteriorRings_r(h, poly.get()), 2);
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(same(ring_from_geos(GEOSGetInteriorRingN_r(h, poly.get(), i)), holes[i])) << i;
  const GeosGeom line = ring_to_geos_line(holes[1]);
  EXPECT_EQ(GEOSisClosed_r(h, line.get()), 1);
  EXPECT_EQ(GEOSGeomGetNumPoints_r(h, line.get()), 5);
  EXPECT_TRUE(same(ring_from_geos(line.get()), holes[1]));
  // Domain's own conversion is this one.
  const Domain d(border, holes, 1.0);
  EXPECT_EQ(GEOSEquals_r(h, d.to_geos().get(), polygon_to_geos(d.border(), d.holes()).get()), 1);
}
