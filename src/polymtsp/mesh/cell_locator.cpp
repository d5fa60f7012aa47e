#include "polymtsp/mesh/cell_locator.hpp"

#include <algorithm>
#include <cmath>

#include "polymtsp/geometry/predicates.hpp"

namespace polymtsp::mesh {

CellLocator::CellLocator(const ConvexPartition& P, double buckets_per_cell) : partition_(&P) {
  x0_ = INFINITY;
  y0_ = INFINITY;
  x1_ = -INFINITY;
  y1_ = -INFINITY;
  for (const Point& p : P.points()) {
    x0_ = std::min(x0_, p.x);
    y0_ = std::min(y0_, p.y);
    x1_ = std::max(x1_, p.x);
    y1_ = std::max(y1_, p.y);
  }
  const double w = std::max(x1_ - x0_, 1e-300), h = std::max(y1_ - y0_, 1e-300);
  const double target = std::max(1.0, buckets_per_cell * P.cell_count());
  const double aspect = w / h;
  nx_ = std::clamp(static_cast<int>(std::ceil(std::sqrt(target * aspect))), 1, 4096);
  ny_ = std::clamp(static_cast<int>(std::ceil(target / nx_)), 1, 4096);
  inv_w_ = nx_ / w;
  inv_h_ = ny_ / h;
  std::vector<std::vector<int>> buckets(static_cast<size_t>(nx_) * ny_);
  for (int c = 0; c < P.cell_count(); ++c) {
    double cx0 = INFINITY, cy0 = INFINITY, cx1 = -INFINITY, cy1 = -INFINITY;
    for (const Point& p : P.cell_points(c)) {
      cx0 = std::min(cx0, p.x);
      cy0 = std::min(cy0, p.y);
      cx1 = std::max(cx1, p.x);
      cy1 = std::max(cy1, p.y);
    }
    const int i0 = std::clamp(static_cast<int>((cx0 - x0_) * inv_w_), 0, nx_ - 1);
    const int i1 = std::clamp(static_cast<int>((cx1 - x0_) * inv_w_), 0, nx_ - 1);
    const int j0 = std::clamp(static_cast<int>((cy0 - y0_) * inv_h_), 0, ny_ - 1);
    const int j1 = std::clamp(static_cast<int>((cy1 - y0_) * inv_h_), 0, ny_ - 1);
    const auto pts = P.cell_points(c);
    const int n = static_cast<int>(pts.size());
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        // Separating-axis test: skip buckets that lie entirely outside one edge of the convex
        // cell (boxes slightly enlarged so rounding of the bucket bounds can never drop a cell
        // that touches the bucket; an extra candidate only costs time).
        const double bx0 = x0_ + i / inv_w_, bx1 = x0_ + (i + 1) / inv_w_;
        const double by0 = y0_ + j / inv_h_, by1 = y0_ + (j + 1) / inv_h_;
        const double mx = 1e-9 * (bx1 - bx0) + 1e-300, my = 1e-9 * (by1 - by0) + 1e-300;
        const Point corners[4] = {{bx0 - mx, by0 - my}, {bx1 + mx, by0 - my}, {bx1 + mx, by1 + my}, {bx0 - mx, by1 + my}};
        bool separated = false;
        for (int e = 0; e < n && !separated; ++e) {
          const Point a = pts[e], b = pts[(e + 1) % n];
          bool all_out = true;
          for (const Point& q : corners)
            if (geometry::orientation(a, b, q) != geometry::Orientation::Clockwise) {
              all_out = false;
              break;
            }
          separated = all_out;
        }
        if (!separated) buckets[static_cast<size_t>(j) * nx_ + i].push_back(c);
      }
  }
  start_.assign(buckets.size() + 1, 0);
  for (size_t b = 0; b < buckets.size(); ++b) start_[b + 1] = start_[b] + static_cast<int>(buckets[b].size());
  items_.reserve(start_.back());
  for (auto& b : buckets) items_.insert(items_.end(), b.begin(), b.end());
}

int CellLocator::locate(Point p) const {
  if (!(std::isfinite(p.x) && std::isfinite(p.y))) return -1;
  // The extent test uses the raw coordinates: (x1 - x0) * (nx / w) may round to slightly more
  // than nx, so a test on the scaled value would reject the points on the right or top edge of
  // the box (a fuzzer-style regression: a border vertex with the largest x was "outside W").
  if (p.x < x0_ || p.y < y0_ || p.x > x1_ || p.y > y1_) return -1;
  const double fx = (p.x - x0_) * inv_w_, fy = (p.y - y0_) * inv_h_;
  const int i = std::clamp(static_cast<int>(fx), 0, nx_ - 1), j = std::clamp(static_cast<int>(fy), 0, ny_ - 1);
  const size_t b = static_cast<size_t>(j) * nx_ + i;
  // The bucket index is a monotone function of the coordinate (same subtraction and scaling as
  // for the cell boxes), so a cell whose closed box contains p is always listed in p's bucket.
  for (int k = start_[b]; k < start_[b + 1]; ++k) {
    const int c = items_[k];
    const auto pts = partition_->cell_points(c);
    if (geometry::point_in_convex(pts.data(), static_cast<int>(pts.size()), p) != geometry::PointInConvex::Outside) return c;
  }
  return -1;
}

int CellLocator::locate_from(int from, Point p) const {
  const int c = walk(from, p);
  return c >= 0 ? c : locate(p);
}

int CellLocator::walk(int from, Point p) const {
  // A visibility walk: step into the neighbour across the first edge that p is strictly beyond
  // (never straight back). It may cycle in a non-Delaunay partition, hence the step limit.
  int cur = from, prev = -1;
  for (int step = 0; step < kMaxWalk; ++step) {
    const auto pts = partition_->cell_points(cur);
    const auto& nbs = partition_->cell(cur).neighbors;
    const int n = static_cast<int>(pts.size());
    int next = -1;
    bool beyond = false, on_edge = false;
    for (int e = 0; e < n; ++e) {
      const geometry::Orientation o = geometry::orientation(pts[e], pts[e + 1 == n ? 0 : e + 1], p);
      if (o == geometry::Orientation::Clockwise) {
        beyond = true;
        if (nbs[e] >= 0 && nbs[e] != prev) {
          next = nbs[e];
          break;
        }
      } else if (o == geometry::Orientation::Collinear) {
        on_edge = true;
      }
    }
    if (!beyond) {
      // p is in the closed cell: the answer for `from`; elsewhere only strictly inside.
      if (cur == from || !on_edge) return cur;
      break;
    }
    if (next < 0) break;
    prev = cur;
    cur = next;
  }
  return -1;
}

}  // namespace polymtsp::mesh
