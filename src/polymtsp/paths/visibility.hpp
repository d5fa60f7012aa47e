#pragma once
// Everything visible from a point or a map vertex, by expanding a view cone across the diagonals
// of the convex partition (the convex-cell analogue of triangular expansion). Inside a convex cell
// reached through a chain of diagonals whose angular intervals still overlap, every vertex in the
// remaining cone is visible. Cost is proportional to the cells the cones reach, not to v.
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "polymtsp/mesh/environment.hpp"

namespace polymtsp::paths {

using geometry::Point;

/// Cities bucketed by their cell, so an expansion can report visible cities too.
class CityCells {
 public:
  CityCells(const mesh::Environment& env, const std::vector<Point>& cities);
  std::span<const int> in_cell(int c) const { return {ids_.data() + start_[c], ids_.data() + start_[c + 1]}; }
  int cell_of(int city) const { return cell_[city]; }

 private:
  std::vector<int> start_, ids_, cell_;
};

/// A view cone recorded during an expansion: the part of `cell` inside the cone with apex at the
/// source, right boundary through map vertex R and left boundary through map vertex L, is visible
/// from the source; R = kFullCell: all of it. Cone boundaries always pass through map vertices
/// (the ends of the diagonals crossed), so ids are stored instead of points: 12 bytes instead of
/// 48 (a map of 1000 tiny scattered holes records 3.6e7 cones).
struct ConeRecord {
  static constexpr int kFullCell = -1;
  int cell;
  int R, L;
  bool full() const { return R == kFullCell; }
};

class VisibilityExpander {
 public:
  VisibilityExpander(const mesh::Environment& env, const std::vector<Point>& cities, const CityCells& city_cells);

  /// Calls on_vertex(v) for every map vertex and on_city(i) for every city visible from map vertex
  /// u (closed visibility: grazing the boundary counts as visible). Each reported at most once.
  void from_vertex(int u, const std::function<void(int)>& on_vertex, const std::function<void(int)>& on_city) const;

  /// Same from a point p of W lying in (closed) cell `cell`; skip_city is not reported (-1: none).
  void from_point(Point p, int cell, int skip_city, const std::function<void(int)>& on_vertex,
                  const std::function<void(int)>& on_city) const;

  /// When set, every cell an expansion reaches is appended here with its cone.
  void record_cones(std::vector<ConeRecord>* out) const { cones_ = out; }

  /// Limits expansions to a disc of this radius (map units) around the source: diagonals farther
  /// away are not crossed (reported vertices/cities may still lie beyond; callers filter).
  void set_range(double r) const { range_ = r; }

 private:
  void expand(Point u, int cell, int entry, int R, int L, int skip_vertex, int skip_city,
              const std::function<void(int)>& on_vertex, const std::function<void(int)>& on_city) const;
  void start_cell(Point u, int cell, int skip_vertex, int skip_city, const std::function<void(int)>& on_vertex,
                  const std::function<void(int)>& on_city) const;
  const mesh::Environment* env_;
  const std::vector<Point>* cities_;
  const CityCells* city_cells_;
  mutable std::vector<unsigned> vstamp_, cstamp_;
  mutable unsigned stamp_ = 0;
  mutable std::vector<ConeRecord>* cones_ = nullptr;
  mutable double range_ = std::numeric_limits<double>::infinity();
  struct ExpandItem {
    int cell, entry;
    int R, L;  // map vertex ids on the cone's boundaries
  };
  mutable std::vector<ExpandItem> stack_;  // scratch stack of expand()
};

/// For every cell, the cones through which reflex vertices and cities see into it, so that
/// "does point p (in cell C) see x" is a table lookup plus two orientation tests instead of a
/// walk. Sound (a reported visibility is a segment inside W); it may miss visibility along a
/// single ray exactly through a map vertex, which the cone expansion does not follow.
///
/// Lookup: a dense (node, cell) -> first-entry table when cells x nodes <= kDenseLimit (O(1),
/// 4 bytes per pair: 9.5 MB for an iron-harvest map of 2108 vertices with 570 cities), else a
/// binary search over the cell's node ids (O(log entries of the cell)). Both give the same answer.
/// Memory: 8 bytes per entry (+ 4 for the sparse layout's node ids), see bytes_per_entry().
class VisibilityIndex {
 public:
  /// Largest cells x nodes for the dense table (64 M pairs = 256 MB would be too much next to the
  /// distance fields; 16 M pairs = 64 MB is the cap).
  static constexpr size_t kDenseLimit = size_t{16} << 20;

  /// records[source] = cones of that source (node ids as in GeodesicOracle: map vertices first, so
  /// a cone boundary vertex id is its node id; sources without
  /// records are simply never visible through the index). dense_limit: largest cells x nodes for
  /// which the dense table is built (tests pass 0 to exercise the binary search).
  VisibilityIndex(int cells, const std::vector<Point>& node_points, const std::vector<std::vector<ConeRecord>>& records,
                  size_t dense_limit = kDenseLimit);
  bool visible(Point p, int cell, int node) const;
  size_t entries() const { return entries_.size(); }
  /// Upper bound of the index's bytes per cone entry (sparse layout), for memory estimates.
  static constexpr double bytes_per_entry() { return sizeof(Entry) + sizeof(int); }
  bool dense() const { return !dense_begin_.empty(); }

 private:
  struct Entry {
    int R, L;  // node ids (map vertices) of the cone boundaries; R = ConeRecord::kFullCell: whole cell
  };
  const std::vector<Point>* node_points_;
  size_t nodes_;
  int cells_;
  // Dense layout: a 2-bit summary of every (node, cell) slot, kSlot*, 16 slots per word. At 0.6 MB
  // for cha02 with 570 cities (against 9.5 MB of dense_begin_) it stays in cache, and most SOM
  // queries end there: the slot is empty (never visible) or holds a whole-cell cone.
  static constexpr uint32_t kSlotEmpty = 0, kSlotFull = 1, kSlotCones = 2;
  uint32_t slot_code(size_t slot) const { return (slot_codes_[slot >> 4] >> ((slot & 15) * 2)) & 3u; }
  void build_slot_codes();
  std::vector<uint32_t> slot_codes_;
  std::vector<Entry> entries_;         // dense: node-major, by cell; sparse: cell-major, by node
  std::vector<uint32_t> dense_begin_;  // dense: [node * cells + cell] -> first entry, end = next slot
  std::vector<int> start_;             // sparse: CSR over cells into entries_ / entry_node_
  std::vector<int> entry_node_;        // sparse: source node id of each entry
};

}  // namespace polymtsp::paths
