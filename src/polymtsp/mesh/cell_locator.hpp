#pragma once
// Point location in the convex partition by a uniform bucket grid (paper §4.3, "bucketing",
// average O(1) per query). Each bucket lists the cells whose bounding box overlaps it.
#include <vector>

#include "polymtsp/mesh/convex_partition.hpp"

namespace polymtsp::mesh {

class CellLocator {
 public:
  /// buckets_per_cell: grid resolution, about this many buckets per cell (> 0; 2 is a good default).
  explicit CellLocator(const ConvexPartition& partition, double buckets_per_cell = 4.0);

  /// The cell containing p (closed: boundary points count), or -1 if p is outside W.
  /// When p lies on a shared edge any of the touching cells may be returned.
  int locate(Point p) const;

  /// A cell containing p (closed), found by walking from cell `from` (a valid cell id) when p is
  /// near it: `from` itself when it holds p; otherwise the cell holding p strictly inside, reached
  /// through cell edges that p lies beyond (such a cell is the only one holding p, so locate(p)
  /// gives the same); locate(p) for the rest (p on an edge, behind an obstacle edge, a walk longer
  /// than kMaxWalk cells). For points that moved a little, e.g. SOM nodes (paper §4.3).
  int locate_from(int from, Point p) const;
  /// The walk of locate_from alone: `from` when it holds p (closed), the cell holding p strictly
  /// inside when the walk reaches it within kMaxWalk cells, else -1 (then locate_from asks locate).
  int walk(int from, Point p) const;
  static constexpr int kMaxWalk = 32;

  int grid_width() const { return nx_; }
  int grid_height() const { return ny_; }

 private:
  const ConvexPartition* partition_;
  double x0_, y0_, x1_, y1_, inv_w_, inv_h_;  // extent of the partition's vertices, grid scale
  int nx_, ny_;
  std::vector<int> start_;  // CSR over buckets
  std::vector<int> items_;
};

}  // namespace polymtsp::mesh
