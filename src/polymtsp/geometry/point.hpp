#pragma once
// 2-D points and vectors in map units (the input file's own coordinates).
#include <cmath>
#include <vector>

namespace polymtsp::geometry {

struct Point {
  double x = 0.0;  ///< map units
  double y = 0.0;  ///< map units
};

using Ring = std::vector<Point>;  ///< closed ring, first vertex not repeated at the end

inline Point operator+(Point a, Point b) { return {a.x + b.x, a.y + b.y}; }
inline Point operator-(Point a, Point b) { return {a.x - b.x, a.y - b.y}; }
inline Point operator*(double s, Point a) { return {s * a.x, s * a.y}; }
inline double dot(Point a, Point b) { return a.x * b.x + a.y * b.y; }
inline double cross(Point a, Point b) { return a.x * b.y - a.y * b.x; }
inline double norm(Point a) { return std::hypot(a.x, a.y); }
inline double distance(Point a, Point b) { return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y)); }
/// Exact coordinate identity (no tolerance): used only to match vertices that GEOS returns unchanged.
inline bool same_coordinates(Point a, Point b) { return a.x == b.x && a.y == b.y; }
/// Largest coordinate magnitude accepted anywhere (map vertices, cities, robot starts and ends),
/// map units: beyond it coordinates lose all sub-unit precision and squared lengths approach
/// overflow.
inline constexpr double kMaxCoordinate = 1e15;
/// Finite and within +-kMaxCoordinate on both axes.
inline bool acceptable_coordinates(Point p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.x) <= kMaxCoordinate && std::abs(p.y) <= kMaxCoordinate;
}
/// Point at parameter t in [0,1] on segment a-b.
inline Point lerp(Point a, Point b, double t) { return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}; }

}  // namespace polymtsp::geometry
