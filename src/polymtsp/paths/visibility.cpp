#include "polymtsp/paths/visibility.hpp"

#include <algorithm>

#include "polymtsp/geometry/predicates.hpp"

namespace polymtsp::paths {

using geometry::Orientation;
using geometry::orientation;

CityCells::CityCells(const mesh::Environment& env, const std::vector<Point>& cities) {
  const int C = env.partition().cell_count();
  cell_.resize(cities.size());
  std::vector<int> count(C + 1, 0);
  for (size_t i = 0; i < cities.size(); ++i) {
    cell_[i] = env.locate(cities[i]);
    if (cell_[i] >= 0) ++count[cell_[i] + 1];
  }
  start_.assign(C + 1, 0);
  for (int c = 0; c < C; ++c) start_[c + 1] = start_[c] + count[c + 1];
  ids_.resize(start_[C]);
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (size_t i = 0; i < cities.size(); ++i)
    if (cell_[i] >= 0) ids_[fill[cell_[i]]++] = static_cast<int>(i);
}

VisibilityExpander::VisibilityExpander(const mesh::Environment& env, const std::vector<Point>& cities, const CityCells& cc)
    : env_(&env), cities_(&cities), city_cells_(&cc) {
  vstamp_.assign(env.partition().vertex_count(), 0);
  cstamp_.assign(cities.size(), 0);
}

namespace {
double point_segment_distance(Point p, Point a, Point b) {
  const Point ab = b - a;
  const double len2 = geometry::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(geometry::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return geometry::distance(p, geometry::lerp(a, b, t));
}
// Direction x lies in the closed cone from u between right boundary R and left boundary L
// (the cone is narrower than 180 degrees).
inline bool in_cone(Point u, Point R, Point L, Point x) {
  return orientation(u, R, x) != Orientation::Clockwise && orientation(u, L, x) != Orientation::CounterClockwise;
}
}  // namespace

void VisibilityExpander::expand(Point u, int cell0, int entry0, int R0, int L0, int skip_vertex, int skip_city,
                                const std::function<void(int)>& on_vertex, const std::function<void(int)>& on_city) const {
  // Depth-first over (cell, entry edge, cone) with an explicit stack: chains of thousands of
  // cells in large maps must not exhaust the call stack.
  using Item = ExpandItem;
  std::vector<Item>& stack = stack_;
  const size_t base = stack.size();
  stack.push_back({cell0, entry0, R0, L0});
  const auto& P = env_->partition();
  while (stack.size() > base) {
    const Item it = stack.back();
    stack.pop_back();
    const int cell = it.cell;
    const Point R = P.point(it.R), L = P.point(it.L);
    const mesh::Cell& c = P.cell(cell);
    const int n = static_cast<int>(c.vertices.size());
    if (cones_) cones_->push_back({cell, it.R, it.L});
    for (int i = 0; i < n; ++i) {
      const int v = c.vertices[i];
      if (v == skip_vertex || vstamp_[v] == stamp_) continue;
      if (in_cone(u, R, L, P.point(v))) {
        vstamp_[v] = stamp_;
        on_vertex(v);
      }
    }
    for (int ci : city_cells_->in_cell(cell)) {
      if (ci == skip_city || cstamp_[ci] == stamp_) continue;
      if (in_cone(u, R, L, (*cities_)[ci])) {
        cstamp_[ci] = stamp_;
        on_city(ci);
      }
    }
    for (int k = 0; k < n; ++k) {
      if (k == it.entry || c.neighbors[k] < 0) continue;
      const Point p = P.point(c.vertices[k]), q = P.point(c.vertices[(k + 1) % n]);
      // Only edges with u on their inner side are exits (u sees them from inside the cell).
      if (orientation(p, q, u) != Orientation::CounterClockwise) continue;
      if (range_ < std::numeric_limits<double>::infinity() && point_segment_distance(u, p, q) > range_) continue;
      const bool cut_r = orientation(u, R, p) == Orientation::CounterClockwise;
      const bool cut_l = orientation(u, L, q) == Orientation::Clockwise;
      const Point nR = cut_r ? p : R, nL = cut_l ? q : L;
      if (orientation(u, nR, nL) != Orientation::CounterClockwise) continue;  // empty or a single ray
      stack.push_back({c.neighbors[k], c.twin[k], cut_r ? c.vertices[k] : it.R, cut_l ? c.vertices[(k + 1) % n] : it.L});
    }
  }
}

void VisibilityExpander::start_cell(Point u, int cell, int skip_vertex, int skip_city, const std::function<void(int)>& on_vertex,
                                    const std::function<void(int)>& on_city) const {
  const auto& P = env_->partition();
  const mesh::Cell& c = P.cell(cell);
  const int n = static_cast<int>(c.vertices.size());
  if (cones_) cones_->push_back({cell, ConeRecord::kFullCell, ConeRecord::kFullCell});
  for (int v : c.vertices)
    if (v != skip_vertex && vstamp_[v] != stamp_) {
      vstamp_[v] = stamp_;
      on_vertex(v);
    }
  for (int ci : city_cells_->in_cell(cell))
    if (ci != skip_city && cstamp_[ci] != stamp_) {
      cstamp_[ci] = stamp_;
      on_city(ci);
    }
  for (int k = 0; k < n; ++k) {
    if (c.neighbors[k] < 0) continue;
    const Point a = P.point(c.vertices[k]), b = P.point(c.vertices[(k + 1) % n]);
    if (orientation(a, b, u) != Orientation::CounterClockwise) continue;  // u on this edge's line
    if (range_ < std::numeric_limits<double>::infinity() && point_segment_distance(u, a, b) > range_) continue;
    expand(u, c.neighbors[k], c.twin[k], c.vertices[k], c.vertices[(k + 1) % n], skip_vertex, skip_city, on_vertex, on_city);
  }
}

void VisibilityExpander::from_vertex(int u, const std::function<void(int)>& on_vertex,
                                     const std::function<void(int)>& on_city) const {
  ++stamp_;
  const Point pu = env_->partition().point(u);
  for (const mesh::Incidence& inc : env_->partition().incident(u)) start_cell(pu, inc.cell, u, -1, on_vertex, on_city);
}

void VisibilityExpander::from_point(Point p, int cell, int skip_city, const std::function<void(int)>& on_vertex,
                                    const std::function<void(int)>& on_city) const {
  ++stamp_;
  const auto& P = env_->partition();
  const auto pts = P.cell_points(cell);
  const int n = static_cast<int>(pts.size());
  // p on the boundary of its cell: the cells across the edges through p are start cells too.
  const mesh::Cell& c = P.cell(cell);
  for (int i = 0; i < n; ++i) {
    if (geometry::same_coordinates(pts[i], p)) {  // p is a map vertex
      vstamp_[c.vertices[i]] = stamp_;
      for (const mesh::Incidence& inc : P.incident(c.vertices[i]))
        start_cell(p, inc.cell, c.vertices[i], skip_city, on_vertex, on_city);
      return;
    }
  }
  start_cell(p, cell, -1, skip_city, on_vertex, on_city);
  for (int i = 0; i < n; ++i) {
    if (c.neighbors[i] < 0) continue;
    // On the diagonal itself, not merely on its line (a cell may have collinear edges).
    if (geometry::segment_relation(pts[i], pts[(i + 1) % n], p, p) == geometry::SegmentRelation::Touching)
      start_cell(p, c.neighbors[i], -1, skip_city, on_vertex, on_city);
  }
}

VisibilityIndex::VisibilityIndex(int cells, const std::vector<Point>& node_points,
                                 const std::vector<std::vector<ConeRecord>>& records, size_t dense_limit)
    : node_points_(&node_points), nodes_(records.size()), cells_(cells) {
  size_t total = 0;
  for (const auto& rec : records) total += rec.size();
  entries_.reserve(total);
  // The dense table indexes entries with 32 bits (cells x nodes <= 16 M keeps the entry count far
  // below that; the test only guards the assumption).
  if (static_cast<size_t>(cells) * nodes_ <= dense_limit && total > 0 && total < std::numeric_limits<uint32_t>::max()) {
    // Node-major: the entries of one source are contiguous and ordered by cell, and slot
    // (node, cell) -> first entry. The SOM asks about one target (a city) from many nearby nodes
    // in a row, so its lookups stay inside one source's small slice of the table and entries.
    dense_begin_.assign(static_cast<size_t>(cells) * nodes_ + 1, 0);
    std::vector<int> count(cells);
    for (size_t node = 0; node < nodes_; ++node) {
      const auto& rec = records[node];
      std::fill(count.begin(), count.end(), 0);
      for (const ConeRecord& r : rec) ++count[r.cell];
      const size_t base = static_cast<size_t>(node) * cells;
      uint32_t at = static_cast<uint32_t>(entries_.size());
      for (int c = 0; c < cells; ++c) {
        dense_begin_[base + c] = at;
        at += static_cast<uint32_t>(count[c]);
      }
      // Stable counting sort of this source's records by cell.
      std::vector<uint32_t> fill(dense_begin_.begin() + static_cast<long>(base),
                                 dense_begin_.begin() + static_cast<long>(base) + cells);
      entries_.resize(entries_.size() + rec.size());
      for (const ConeRecord& r : rec) entries_[fill[r.cell]++] = {r.R, r.L};
    }
    dense_begin_.back() = static_cast<uint32_t>(entries_.size());
    build_slot_codes();
    return;
  }
  // Cell-major CSR with the source id of every entry, for a binary search per query.
  std::vector<int> count(cells + 1, 0);
  for (const auto& rec : records)
    for (const ConeRecord& r : rec) ++count[r.cell + 1];
  start_.assign(cells + 1, 0);
  for (int c = 0; c < cells; ++c) start_[c + 1] = start_[c] + count[c + 1];
  entries_.resize(total);
  entry_node_.resize(total);
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  // Sources in increasing order, so each cell's entries end up sorted by node id.
  for (size_t node = 0; node < records.size(); ++node)
    for (const ConeRecord& r : records[node]) {
      entry_node_[fill[r.cell]] = static_cast<int>(node);
      entries_[fill[r.cell]++] = {r.R, r.L};
    }
}

void VisibilityIndex::build_slot_codes() {
  const size_t slots = dense_begin_.size() - 1;
  slot_codes_.assign((slots + 15) / 16, 0);
  for (size_t slot = 0; slot < slots; ++slot) {
    uint32_t code = kSlotEmpty;
    for (uint32_t k = dense_begin_[slot]; k < dense_begin_[slot + 1]; ++k) {
      if (entries_[k].R == ConeRecord::kFullCell) {
        code = kSlotFull;
        break;
      }
      code = kSlotCones;
    }
    slot_codes_[slot >> 4] |= code << ((slot & 15) * 2);
  }
}

bool VisibilityIndex::visible(Point p, int cell, int node) const {
  const std::vector<Point>& pts = *node_points_;
  if (!dense_begin_.empty()) {
    const size_t slot = static_cast<size_t>(node) * cells_ + cell;
    // An empty slot sees nothing, a whole-cell cone sees every p: the answer of the entry scan
    // below, without touching the large tables.
    const uint32_t code = slot_code(slot);
    if (code != kSlotCones) return code == kSlotFull;
    // The entries of slot (node, cell) run to the begin of the next slot; none is a whole cell.
    const Point u = pts[node];
    for (uint32_t k = dense_begin_[slot]; k < dense_begin_[slot + 1]; ++k)
      if (in_cone(u, pts[entries_[k].R], pts[entries_[k].L], p)) return true;
    return false;
  }
  const Point u = pts[node];
  auto seen = [&](const Entry& x) { return x.R == ConeRecord::kFullCell || in_cone(u, pts[x.R], pts[x.L], p); };
  const int* b = entry_node_.data() + start_[cell];
  const int* e = entry_node_.data() + start_[cell + 1];
  for (const int* it = std::lower_bound(b, e, node); it != e && *it == node; ++it)
    if (seen(entries_[it - entry_node_.data()])) return true;
  return false;
}

}  // namespace polymtsp::paths
