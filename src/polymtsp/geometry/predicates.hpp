#pragma once
// Named geometric predicates with enum results (no tolerance-based equality anywhere).
//
// orientation() is exact for double inputs: a floating-point filter (Shewchuk's error bound
// for the 2x2 determinant) decides almost every call; near-degenerate cases (common: SOM nodes
// move along path segments, so they are collinear with map vertices) fall back to an exact
// expansion-arithmetic evaluation.
#include <cmath>
#include <limits>

#include "polymtsp/geometry/point.hpp"

namespace polymtsp::geometry {

enum class Orientation { Clockwise = -1, Collinear = 0, CounterClockwise = 1 };

/// Exact orientation by floating-point expansion arithmetic (slow path of orientation()).
Orientation orientation_exact(Point a, Point b, Point c);

/// Side of c relative to the directed line a->b. O(1), exact.
inline Orientation orientation(Point a, Point b, Point c) {
  // Shewchuk's orient2d filter: det = (b-a) x (c-a) evaluated as detleft - detright; the
  // bound (3 + 16 eps) eps * (|detleft| + |detright|) guarantees the sign of the rounded result.
  // Written with one predictable test per outcome instead of Shewchuk's branches on the signs of
  // detleft and detright, which mispredict on the cell tests of moving points. The answers are
  // his filter's whenever no product underflows (Domain's coordinate limit rules out overflow):
  // when the signs differ or one product is 0, |det| = |detleft| + |detright| exceeds the bound,
  // and both products 0 is Collinear. Where errbound * detsum underflows to 0 with det == 0 his
  // filter answered CounterClockwise; this one asks orientation_exact.
  const double detleft = (a.x - c.x) * (b.y - c.y);
  const double detright = (a.y - c.y) * (b.x - c.x);
  const double det = detleft - detright;
  constexpr double eps = std::numeric_limits<double>::epsilon() / 2.0;
  constexpr double errbound = (3.0 + 16.0 * eps) * eps;
  const double bound = errbound * (std::fabs(detleft) + std::fabs(detright));
  if (det > bound) return Orientation::CounterClockwise;
  if (det < -bound) return Orientation::Clockwise;
  if (detleft == 0.0 && detright == 0.0) return Orientation::Collinear;
  return orientation_exact(a, b, c);
}

enum class PointInConvex { Outside, Boundary, Inside };

/// Locates p relative to a convex polygon given counter-clockwise (n >= 3). O(n).
PointInConvex point_in_convex(const Point* poly, int n, Point p);

enum class SegmentRelation { Disjoint, Touching, Crossing };

/// Relation of closed segments a-b and c-d: Crossing = proper interior crossing,
/// Touching = they share at least one point otherwise (endpoint, collinear overlap), Disjoint.
SegmentRelation segment_relation(Point a, Point b, Point c, Point d);

}  // namespace polymtsp::geometry
