#include "polymtsp/paths/geodesic_oracle.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iterator>
#include <limits>
#include <thread>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/geometry/predicates.hpp"
#include "polymtsp/parallel_for.hpp"

namespace polymtsp::paths {

using geometry::distance;
using geometry::Orientation;
using geometry::orientation;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr size_t kEdgeRecordBytes = 16;  // sizeof(GeodesicOracle::Edge), checked in index_graph

int resolve_threads(int threads) {
  if (threads > 0) return threads;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw == 0 ? 1 : static_cast<int>(hw);
}

// Rate-limits a progress callback to whole percent steps. Always reports the start (0 done: the
// worker that ticks may otherwise first report when the other threads have done everything, so a
// stage would show only its end) and the end.
class ProgressTicker {
 public:
  ProgressTicker(const ProgressFn& fn, PreprocessStage stage, int total) : fn_(fn), stage_(stage), total_(total) {
    if (fn_ && total_ > 0) {
      fn_(stage_, 0, total_);
      last_ = 0;
    }
  }
  // `done` counts items started (parallel_for's tick), so "total" is left to finish(), which runs
  // after the workers joined: the stage's last line then includes all of its work.
  void operator()(int done) {
    if (!fn_ || done >= total_) return;
    const long long pct = total_ > 0 ? 100LL * done / total_ : 100;
    if (pct == last_) return;
    last_ = pct;
    fn_(stage_, done, total_);
  }
  void finish() {
    if (fn_) fn_(stage_, total_, total_);
  }

 private:
  const ProgressFn& fn_;
  PreprocessStage stage_;
  int total_;
  long long last_ = -1;
};

// A segment from reflex vertex u to x can be part of a shortest path only if it is tangent at u:
// the line through u and x does not enter the obstacle locally (u's ring neighbours are not on
// opposite sides), so the path can wrap around u.
bool tangent_at(const mesh::ConvexPartition& P, int u, Point x) {
  const Point pu = P.point(u), pa = P.point(P.prev_on_ring(u)), pb = P.point(P.next_on_ring(u));
  const Orientation oa = orientation(pu, x, pa), ob = orientation(pu, x, pb);
  return !((oa == Orientation::CounterClockwise && ob == Orientation::Clockwise) ||
           (oa == Orientation::Clockwise && ob == Orientation::CounterClockwise));
}

// The edges out of graph node u (map vertex < V, else city u - V) through `ex`: from a reflex
// vertex the tangent segments, from a city every visible node; convex vertices have none.
// Calls edge(node, length) for each.
template <class Edge>
void expand_edges(const mesh::ConvexPartition& P, const VisibilityExpander& ex, const std::vector<Point>& cities,
                  const CityCells& cells, int u, Edge edge) {
  const int V = P.vertex_count();
  if (u < V) {
    if (!P.is_reflex(u)) return;  // convex vertices are never interior to a shortest path
    const Point pu = P.point(u);
    ex.from_vertex(
        u,
        [&](int w) {
          if (tangent_at(P, u, P.point(w))) edge(w, distance(pu, P.point(w)));
        },
        [&](int c) {
          if (tangent_at(P, u, cities[c])) edge(V + c, distance(pu, cities[c]));
        });
    return;
  }
  const int c = u - V;
  const Point pc = cities[c];
  ex.from_point(
      pc, cells.cell_of(c), c, [&](int w) { edge(w, distance(pc, P.point(w))); },
      [&](int d) { edge(V + d, distance(pc, cities[d])); });
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

const char* stage_name(PreprocessStage stage) {
  switch (stage) {
    case PreprocessStage::ReadMap:
      return "reading the map";
    case PreprocessStage::FreeSpace:
      return "free space and convex cells";
    case PreprocessStage::Depot:
      return "depot";
    case PreprocessStage::GraphEstimate:
      return "memory estimate";
    case PreprocessStage::VisibilityGraph:
      return "visibility graph";
    case PreprocessStage::GraphIndex:
      return "graph index";
    case PreprocessStage::FieldSetup:
      return "field memory";
    case PreprocessStage::DistanceFields:
      return "distance fields";
    case PreprocessStage::FieldChecks:
      return "connectivity and move bounds";
  }
  return "?";
}

namespace {
double exact_field_bytes(int vertices, int cities) {
  return static_cast<double>(cities) * (static_cast<double>(vertices) + cities) * (sizeof(double) + sizeof(int));
}
}  // namespace

FieldLayout field_layout(int vertices, int cities, bool node_queries, double exact_limit) {
  if (exact_field_bytes(vertices, cities) <= exact_limit) return FieldLayout::Exact;
  return node_queries ? FieldLayout::Compact : FieldLayout::Paths;
}

double field_bytes(int vertices, int cities, bool node_queries, double exact_limit) {
  const FieldLayout layout = field_layout(vertices, cities, node_queries, exact_limit);
  if (layout == FieldLayout::Exact) return exact_field_bytes(vertices, cities);
  const double n = cities, v = vertices;
  const double paths = n * (n - 1) / 2 * sizeof(double) + n * (v + n) * sizeof(uint16_t);
  return layout == FieldLayout::Compact ? paths + n * v * sizeof(float) : paths;
}

double GraphEstimate::megabytes() const {
  // Per edge: the build list's pair, the final edge record (target, length, in-list position)
  // and the compact layout's in-list entry (counted in either layout).
  return (edges * (sizeof(std::pair<int, double>) + kEdgeRecordBytes + sizeof(int)) +
          cones * (sizeof(ConeRecord) + VisibilityIndex::bytes_per_entry())) /
         (1024.0 * 1024.0);
}

GraphEstimate estimate_graph(const mesh::Environment& env, const std::vector<Point>& cities, int samples) {
  const auto& P = env.partition();
  const int V = P.vertex_count(), n = static_cast<int>(cities.size());
  std::vector<int> sources;
  for (int v = 0; v < V; ++v)
    if (P.is_reflex(v)) sources.push_back(v);
  for (int c = 0; c < n; ++c) sources.push_back(V + c);
  GraphEstimate est;
  est.sources = static_cast<int>(sources.size());
  if (sources.empty()) return est;
  const CityCells cells(env, cities);
  const VisibilityExpander ex(env, cities, cells);
  std::vector<ConeRecord> cones;
  ex.record_cones(&cones);
  const int S = std::clamp(samples, 1, est.sources);
  long long edges = 0, cone_count = 0;
  for (int i = 0; i < S; ++i) {
    // Evenly spaced, the first and the last source included (for S > 1).
    const int u = sources[S == 1 ? 0 : static_cast<size_t>(i) * (sources.size() - 1) / (S - 1)];
    cones.clear();
    expand_edges(P, ex, cities, cells, u, [&](int, double) { ++edges; });
    cone_count += static_cast<long long>(cones.size());
  }
  ex.record_cones(nullptr);
  est.sampled = S;
  const double scale = static_cast<double>(est.sources) / S;
  est.edges = static_cast<double>(edges) * scale;
  est.cones = static_cast<double>(cone_count) * scale;
  return est;
}

GeodesicOracle::GeodesicOracle(const mesh::Environment& env, std::vector<Point> cities, int threads, ProgressFn progress,
                               std::optional<FieldLayout> layout)
    : env_(&env), cities_(std::move(cities)), progress_(std::move(progress)) {
  V_ = env.partition().vertex_count();
  n_ = static_cast<int>(cities_.size());
  N_ = V_ + n_;
  stats_.threads = resolve_threads(threads);
  auto t0 = std::chrono::steady_clock::now();
  build_graph(stats_.threads);
  stats_.visibility_seconds = seconds_since(t0);
  t0 = std::chrono::steady_clock::now();
  const std::clock_t cpu0 = std::clock();
  build_fields(stats_.threads, layout ? *layout : field_layout(V_, n_));
  stats_.fields_seconds = seconds_since(t0);
  stats_.fields_cpu_seconds = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  run_stage(progress_, PreprocessStage::FieldChecks, [&] {
    check_connected();
    build_cell_bounds();
  });
}

void GeodesicOracle::check_connected() const {
  for (int i = 1; i < n_; ++i)
    if (!std::isfinite(field(0, V_ + i)))
      throw InputError(fmt::format("city {} at ({}, {}) is not reachable from city 0", i, cities_[i].x, cities_[i].y));
  // Reachability is symmetric and transitive in exact arithmetic, so every pair is then connected;
  // rounding at huge coordinates can break that (a fuzzed map offset by 3e8 gave a finite
  // 0-i and 0-j but no path i-j, and a plan that misses a city). O(n^2), below the fields' n (v + n).
  for (int i = 1; i < n_; ++i)
    if (const int j = first_unreached_[i]; j >= 0)
      throw InputError(
          fmt::format("no path found from city {} at ({}, {}) to city {} at ({}, {}): the map is numerically "
                      "degenerate (coordinates too large for its detail?)",
                      i, cities_[i].x, cities_[i].y, j, cities_[j].x, cities_[j].y));
}

GeodesicOracle::~GeodesicOracle() = default;

void GeodesicOracle::build_graph(int threads) {
  const auto& P = env_->partition();
  city_cells_ = std::make_unique<CityCells>(*env_, cities_);
  for (int i = 0; i < n_; ++i)
    if (city_cells_->cell_of(i) < 0)
      throw InputError(fmt::format("city {} at ({}, {}) is outside the free space", i, cities_[i].x, cities_[i].y));
  std::vector<std::vector<std::pair<int, double>>> adj(N_);
  std::vector<std::unique_ptr<VisibilityExpander>> ex;
  for (int t = 0; t < threads; ++t) ex.push_back(std::make_unique<VisibilityExpander>(*env_, cities_, *city_cells_));
  std::vector<std::vector<ConeRecord>> cones(N_);
  node_points_.resize(N_);
  for (int v = 0; v < V_; ++v) node_points_[v] = P.point(v);
  for (int c = 0; c < n_; ++c) node_points_[V_ + c] = cities_[c];
  ProgressTicker tick(progress_, PreprocessStage::VisibilityGraph, N_);
  parallel_for(
      N_, threads,
      [&](int u, int t) {
        auto& out = adj[u];
        ex[t]->record_cones(&cones[u]);
        expand_edges(P, *ex[t], cities_, *city_cells_, u, [&](int w, double len) { out.emplace_back(w, len); });
        std::sort(out.begin(), out.end());  // deterministic order whatever the thread schedule
        // Reflex targets (expanded by Dijkstra) first, then the sinks.
        std::stable_partition(out.begin(), out.end(),
                              [&](const std::pair<int, double>& e) { return e.first < V_ && P.is_reflex(e.first); });
        ex[t]->record_cones(nullptr);
      },
      [&](int done) { tick(done); });
  tick.finish();
  run_stage(progress_, PreprocessStage::GraphIndex, [&] { index_graph(std::move(adj), std::move(cones)); });
}

void GeodesicOracle::index_graph(std::vector<std::vector<std::pair<int, double>>> adj,
                                 std::vector<std::vector<ConeRecord>> cones) {
  const auto& P = env_->partition();
  vis_index_ = std::make_unique<VisibilityIndex>(P.cell_count(), node_points_, cones);
  cones = {};  // the records are in the index now
  stats_.cone_entries = static_cast<long long>(vis_index_->entries());
  adj_start_.assign(N_ + 1, 0);
  adj_relay_end_.assign(N_, 0);
  adj_vertex_end_.assign(N_, 0);
  for (int u = 0; u < N_; ++u) {
    adj_start_[u + 1] = adj_start_[u] + static_cast<int>(adj[u].size());
    adj_relay_end_[u] = adj_start_[u] + static_cast<int>(std::count_if(adj[u].begin(), adj[u].end(), [&](const auto& e) {
                          return e.first < V_ && P.is_reflex(e.first);
                        }));
    // The sinks are in ascending node order (build_graph): convex vertices, then cities.
    adj_vertex_end_[u] = adj_start_[u] + static_cast<int>(std::count_if(adj[u].begin(), adj[u].end(),
                                                                        [&](const auto& e) { return e.first < V_; }));
  }
  static_assert(sizeof(Edge) == kEdgeRecordBytes, "GraphEstimate::megabytes counts 16-byte edge records");
  adj_.resize(adj_start_[N_]);
  for (int u = 0; u < N_; ++u)
    for (size_t k = 0; k < adj[u].size(); ++k) adj_[adj_start_[u] + k] = {adj[u][k].second, adj[u][k].first, 0};
  stats_.edges = adj_start_[N_];
}

// Min-heap of graph nodes keyed by tentative distance, with decrease-key: each node is in it at
// most once, so a Dijkstra run pops every reached reflex vertex exactly once (a heap with lazy
// deletion popped each about five times on the grid maps of scripts/make_large_map.py). 4-ary:
// fewer levels than binary for the same comparisons per level.
struct GeodesicOracle::DijkstraScratch {
  std::vector<std::pair<double, int>> heap;  // (key, node)
  std::vector<int> pos;                      // node -> index in heap, -1 when not in it
  std::vector<int> hits;                     // dijkstra: the improving edges of the popped node

  void push_or_decrease(int node, double key) {
    int i = pos[node];
    if (i < 0) {
      i = static_cast<int>(heap.size());
      heap.emplace_back(key, node);
    }
    sift_up(i, key, node);
  }
  int pop() {
    const int top = heap.front().second;
    pos[top] = -1;
    const std::pair<double, int> last = heap.back();
    heap.pop_back();
    if (!heap.empty()) sift_down(last);
    return top;
  }
  bool empty() const { return heap.empty(); }
  int top() const { return heap.front().second; }

 private:
  void place(int i, double key, int node) {
    heap[i] = {key, node};
    pos[node] = i;
  }
  void sift_up(int i, double key, int node) {
    while (i > 0) {
      const int parent = (i - 1) / 4;
      if (!(key < heap[parent].first)) break;
      place(i, heap[parent].first, heap[parent].second);
      i = parent;
    }
    place(i, key, node);
  }
  void sift_down(std::pair<double, int> x) {
    const int n = static_cast<int>(heap.size());
    int i = 0;
    for (;;) {
      const int first = 4 * i + 1;
      if (first >= n) break;
      int best = first;
      const int end = std::min(first + 4, n);
      for (int k = first + 1; k < end; ++k)
        if (heap[k].first < heap[best].first) best = k;
      if (!(heap[best].first < x.first)) break;
      place(i, heap[best].first, heap[best].second);
      i = best;
    }
    place(i, x.first, x.second);
  }
};

void GeodesicOracle::dijkstra(int source, const std::vector<std::pair<int, double>>& source_adj, double* dist, int* pred,
                              DijkstraScratch& scratch, uint16_t* code, bool vertices_only) const {
  std::fill(dist, dist + N_, kInf);
  if (pred) std::fill(pred, pred + N_, -1);
  if (code) std::fill(code, code + N_, uint16_t{0xFFFF});
  dist[source] = 0.0;
  if (scratch.pos.size() != static_cast<size_t>(N_)) scratch.pos.assign(N_, -1);
  scratch.heap.clear();
  const Edge* const edge = adj_.data();
  // Only reflex vertices are expanded; cities and convex vertices are sinks. Each node's edges
  // list its reflex targets first (adj_relay_end_), so the sinks need no test.
  // k: the edge's index in adj_; -1 for the source's edges.
  auto improve = [&](int u, int w, double nd, bool relay, int k) {
    dist[w] = nd;
    if (pred) pred[w] = u;
    if (code) code[w] = k < 0 ? PredRow::kSourceCode : edge[k].in_pos;
    if (relay) scratch.push_or_decrease(w, nd);
  };
  const auto& P = env_->partition();
  for (const auto& [w, l] : source_adj)
    if (const double nd = 0.0 + l; nd < dist[w]) improve(source, w, nd, w < V_ && P.is_reflex(w), -1);
  std::vector<int>& hits = scratch.hits;
  while (!scratch.empty()) {
    const int u = scratch.pop();
    const double d = dist[u];
    const int begin = adj_start_[u], relay_end = adj_relay_end_[u];
    const int end = vertices_only ? adj_vertex_end_[u] : adj_start_[u + 1];
    // The next node to pop is most likely the heap's top now: start fetching its edges (a row
    // is ~10 cache lines at a random place of the edge array) while u's are relaxed.
    if (!scratch.empty()) {
      const int v = scratch.top();
      const char* first = reinterpret_cast<const char*>(edge + adj_start_[v]);
      const char* last = reinterpret_cast<const char*>(edge + (vertices_only ? adj_vertex_end_[v] : adj_start_[v + 1]));
      for (const char* line = first; line < last; line += 64) __builtin_prefetch(line);
    }
    if (hits.size() < static_cast<size_t>(end - begin)) hits.resize(end - begin);
    // Two passes over u's edges, the same relaxations in the same order as one: the first only
    // collects the edges that improve their target's current value, without branches (about one
    // edge in five does; a branch per edge mispredicted and serialised the dist[] loads), the
    // second re-tests each (an earlier update may have lowered a repeated target) and applies it.
    int m = 0;
    for (int k = begin; k < end; ++k) {
      hits[m] = k;
      m += (d + edge[k].len < dist[edge[k].to]) ? 1 : 0;
    }
    for (int i = 0; i < m; ++i) {
      const int k = hits[i], w = edge[k].to;
      if (const double nd = d + edge[k].len; nd < dist[w]) improve(u, w, nd, k < relay_end, k);
    }
  }
}

void GeodesicOracle::build_in_lists() {
  // Every node's reflex in-neighbours in ascending order (edges out of cities are not listed: a
  // field's own city is PredRow::kSourceCode), and each edge's position in its target's list.
  in_start_.assign(N_ + 1, 0);
  for (int u = 0; u < V_; ++u)
    for (int k = adj_start_[u]; k < adj_start_[u + 1]; ++k) ++in_start_[adj_[k].to + 1];
  for (int w = 0; w < N_; ++w) in_start_[w + 1] += in_start_[w];
  in_from_.resize(in_start_[N_]);
  std::vector<int> fill(in_start_.begin(), in_start_.end() - 1);
  for (int u = 0; u < V_; ++u)
    for (int k = adj_start_[u]; k < adj_start_[u + 1]; ++k) {
      const int w = adj_[k].to;
      adj_[k].in_pos = static_cast<uint16_t>(fill[w] - in_start_[w]);
      in_from_[fill[w]++] = u;
    }
}

void GeodesicOracle::store_compact(int c, const double* dist, const uint16_t* code) {
  if (layout_ == FieldLayout::Compact) {
    float* row = &vdist_[static_cast<size_t>(c) * V_];
    for (int w = 0; w < V_; ++w) row[w] = static_cast<float>(dist[w]);
  }
  // Field c holds the pairs (c, d > c), the ones city_distance reads (the smaller index's field).
  double* tri = city_tri_.data() + static_cast<size_t>(c) * (2 * static_cast<size_t>(n_) - c - 1) / 2;
  for (int d = c + 1; d < n_; ++d) tri[d - c - 1] = dist[V_ + d];
  std::copy(code, code + N_, &pcode_[static_cast<size_t>(c) * N_]);
}

void GeodesicOracle::allocate_fields(FieldLayout layout) {
  layout_ = layout;
  if (layout_ != FieldLayout::Exact) {
    int max_in = 0;
    std::vector<int> in_degree(N_, 0);
    for (int u = 0; u < V_; ++u)
      for (int k = adj_start_[u]; k < adj_start_[u + 1]; ++k) max_in = std::max(max_in, ++in_degree[adj_[k].to]);
    if (max_in >= PredRow::kSourceCode) layout_ = FieldLayout::Exact;  // 16-bit codes cannot name them
  }
  if (layout_ != FieldLayout::Exact) {
    build_in_lists();
    // Uninitialised: store_compact writes every vertex value, code and pair (c, d > c) of field c.
    if (layout_ == FieldLayout::Compact) vdist_.resize(static_cast<size_t>(n_) * V_);
    city_tri_.resize(static_cast<size_t>(n_) * (n_ - 1) / 2);
    pcode_.resize(static_cast<size_t>(n_) * N_);
  } else {
    dist_.resize(static_cast<size_t>(n_) * N_);  // uninitialised: every Dijkstra writes its whole row
    pred_.resize(static_cast<size_t>(n_) * N_);
  }
  field_max_.assign(n_, 0.0);
  first_unreached_.assign(n_, -1);
}

void GeodesicOracle::build_fields(int threads, FieldLayout layout) {
  run_stage(progress_, PreprocessStage::FieldSetup, [&] { allocate_fields(layout); });
  const bool compact = layout_ != FieldLayout::Exact;  // Compact or Paths: 16-bit codes, a triangle
  struct Work {
    DijkstraScratch heap;
    std::vector<double> dist;  // Compact: the run's doubles before storing
    std::vector<uint16_t> code;
  };
  std::vector<Work> work(threads);
  ProgressTicker tick(progress_, PreprocessStage::DistanceFields, n_);
  parallel_for(
      n_, threads,
      [&](int c, int t) {
        std::vector<std::pair<int, double>> src;
        const int u = V_ + c;
        for (int k = adj_start_[u]; k < adj_start_[u + 1]; ++k) src.emplace_back(adj_[k].to, adj_[k].len);
        Work& wk = work[t];
        if (!compact) {
          double* row = &dist_[static_cast<size_t>(c) * N_];
          dijkstra(u, src, row, &pred_[static_cast<size_t>(c) * N_], wk.heap);
          summarise_field(c, row);
        } else {
          wk.dist.resize(N_);
          wk.code.resize(N_);
          dijkstra(u, src, wk.dist.data(), nullptr, wk.heap, wk.code.data());  // the codes replace pred
          store_compact(c, wk.dist.data(), wk.code.data());
          summarise_field(c, wk.dist.data());
        }
      },
      [&](int done) { tick(done); });
  tick.finish();
}

GeodesicOracle::FieldRow GeodesicOracle::field_row(int c) const {
  FieldRow r;
  if (layout_ == FieldLayout::Exact) {
    r.exact_ = &dist_[static_cast<size_t>(c) * N_];
    return r;
  }
  if (layout_ == FieldLayout::Compact) r.vertex_ = &vdist_[static_cast<size_t>(c) * V_];
  r.owner_ = this;
  r.cities_ = city_tri_.data();
  r.c_ = c;
  r.V_ = V_;
  r.n_ = n_;
  return r;
}

GeodesicOracle::PredRow GeodesicOracle::pred_row(int c) const {
  PredRow r;
  if (layout_ == FieldLayout::Exact) {
    r.exact_ = &pred_[static_cast<size_t>(c) * N_];
    return r;
  }
  r.code_ = &pcode_[static_cast<size_t>(c) * N_];
  r.in_start_ = in_start_.data();
  r.in_from_ = in_from_.data();
  r.source_ = V_ + c;
  return r;
}

// Per field, right after its Dijkstra (on the worker that ran it), from the run's doubles: the
// largest finite vertex value as field() returns it (the move bound of move_toward_city; Compact
// stores floats), and the first city d > c it does not reach (check_connected: the pairs
// city_distance reads from field c; every layout keeps those doubles).
void GeodesicOracle::summarise_field(int c, const double* dist) {
  const bool floats = layout_ == FieldLayout::Compact;
  double mx = 0.0;
  for (int w = 0; w < V_; ++w)
    if (const double f = floats ? static_cast<float>(dist[w]) : dist[w]; std::isfinite(f)) mx = std::max(mx, f);
  field_max_[c] = mx;
  for (int d = c + 1; d < n_; ++d)
    if (!std::isfinite(dist[V_ + d])) {
      first_unreached_[c] = d;
      break;
    }
}

void GeodesicOracle::build_cell_bounds() {
  const auto& P = env_->partition();
  cell_reach_diag_.assign(P.cell_count(), kInf);
  for (int k = 0; k < P.cell_count(); ++k) {
    double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
    bool reachable = true;
    for (int w : P.cell(k).vertices) {
      const Point p = P.point(w);
      x0 = std::min(x0, p.x);
      y0 = std::min(y0, p.y);
      x1 = std::max(x1, p.x);
      y1 = std::max(y1, p.y);
      reachable = reachable && reaches(0, w);
    }
    if (reachable) cell_reach_diag_[k] = std::hypot(x1 - x0, y1 - y0);
  }
}

bool GeodesicOracle::reaches(int c, int node) const {
  // Paths: reading a vertex value would re-sum its chain; the predecessor says as much.
  if (layout_ == FieldLayout::Paths) return node == V_ + c || pred_row(c)[node] >= 0;
  return std::isfinite(field(c, node));
}

double GeodesicOracle::city_distance(int i, int j) const {
  // Always read the field of the smaller index, so the matrix is exactly symmetric.
  if (i > j) std::swap(i, j);
  return field(i, V_ + j);
}

std::vector<Point> GeodesicOracle::city_path(int i, int j) const {
  const bool flip = i > j;
  if (flip) std::swap(i, j);
  std::vector<Point> out;
  const PredRow pred = pred_row(i);
  const auto& P = env_->partition();
  for (int u = V_ + j; u >= 0; u = pred[u]) out.push_back(u < V_ ? P.point(u) : cities_[u - V_]);
  // `out` runs from j back to i.
  if (!flip) std::reverse(out.begin(), out.end());
  return out;
}

Node GeodesicOracle::make_node(Point p) const {
  const int c = env_->locate(p);
  if (c < 0) throw InputError(fmt::format("point ({}, {}) is outside the free space", p.x, p.y));
  return {p, c};
}

namespace {
thread_local std::vector<int> tl_chain;
}

double GeodesicOracle::approx_node_city_path(const Node& v, int c, bool refine, std::vector<Point>* path) const {
  const auto& P = env_->partition();
  const FieldRow D = field_row(c);
  const PredRow pred = pred_row(c);
  const int target = V_ + c;
  // Full refinement tests the city first; when the node sees it, the refined path is the
  // straight segment whatever w is, so the vertex search and the chain can be skipped.
  if (refine && vis_index_->visible(v.p, v.cell, target)) {
    if (path) {
      path->clear();
      path->push_back(v.p);
      path->push_back(cities_[c]);
    }
    return distance(v.p, cities_[c]);
  }
  // §4.3: w = argmin over vertices w of the node's cell of |v, w| + |S(w, c)|.
  const mesh::Cell& cell = P.cell(v.cell);
  int best = -1;
  double best_len = kInf;
  for (int w : cell.vertices) {
    // |v, w| >= 0, so a vertex whose field value alone reaches the best sum cannot win (rounding
    // is monotone: fl(|v, w| + D[w]) >= D[w]); its square root is not computed.
    // (Read once: in the Paths layout a read re-sums the vertex's predecessor chain.)
    const double dw = D[w];
    if (!(dw < best_len)) continue;
    const double l = distance(v.p, P.point(w)) + dw;
    if (l < best_len) {
      best_len = l;
      best = w;
    }
  }
  if (best < 0) {
    // No vertex of v's cell has a path to c: v's cell is cut off from the city in the visibility
    // graph. In an exact, connected W that cannot happen (every cell vertex sees a neighbour
    // along W's boundary and the cities are mutually reachable); it does when rounding at huge
    // coordinates breaks the partition (issue 11 item 8: a map offset by 3e8). The only path left
    // to consider is the straight segment; without it there is none, which is the input's defect.
    if (env_->walker().from_point(v.p, v.cell, cities_[c]) != mesh::Visibility::Visible)
      throw InputError(
          fmt::format("no collision-free path from ({}, {}) to city {} at ({}, {}): the map is numerically "
                      "degenerate (coordinates too large for its detail?)",
                      v.p.x, v.p.y, c, cities_[c].x, cities_[c].y));
    if (path) {
      path->clear();
      path->push_back(v.p);
      path->push_back(cities_[c]);
    }
    return distance(v.p, cities_[c]);
  }
  // The chain w ... city c, in a stack buffer when short (the usual case; a thread-local vector
  // otherwise), so this hot path touches no heap or thread-local storage (in the Exact and
  // Compact layouts; Paths re-sums vertex values in exact_vertex_field's own buffer).
  int small[128];
  size_t chain_len = 0;
  int u = best;
  for (; u >= 0 && chain_len < std::size(small); u = pred[u]) small[chain_len++] = u;
  const int* chain = small;
  if (u >= 0) {
    std::vector<int>& big = tl_chain;
    big.assign(small, small + chain_len);
    for (; u >= 0; u = pred[u]) big.push_back(u);
    chain = big.data();
    chain_len = big.size();
  }
  auto node_point = [&](int u) { return u < V_ ? P.point(u) : cities_[u - V_]; };
  size_t cut = 0;
  if (refine) {
    // Full refinement ("pa"): the farthest path vertex directly visible from v replaces the
    // prefix. Testing from the city end backwards finds it with the fewest tests in late epochs,
    // when the city is usually visible. chain[0] is a vertex of v's convex cell: always visible.
    // chain[j >= 1] are reflex vertices or the city, whose view cones the index holds.
    for (size_t j = chain_len - 2; j > 0 && chain_len >= 2; --j)  // the city (last) was tested above
      if (vis_index_->visible(v.p, v.cell, chain[j])) {
        cut = j;
        break;
      }
  }
  const double len = distance(v.p, node_point(chain[cut])) + D[chain[cut]];
  if (path) {
    path->clear();
    path->push_back(v.p);
    for (size_t j = cut; j < chain_len; ++j) path->push_back(node_point(chain[j]));
  }
  return len;
}

double GeodesicOracle::node_city(const Node& v, int c) const { return approx_node_city_path(v, c, true, nullptr); }

namespace {
// A lower bound on half the gap from |x| to the next double towards zero (the smaller of its two
// gaps): adding any d with |d| below this to x rounds back to x. For |x| in [2^e, 2^(e+1)) that
// gap is at least 2^(e-53) >= |x| 2^-54; the product by a power of two is exact (for subnormal
// x it only gets smaller, so stays a lower bound). 0 for x = 0: no skipping there.
double half_gap(double x) { return std::fabs(x) * 0x1p-55; }
}  // namespace

Node GeodesicOracle::move_toward_city(const Node& v, int c, double t) const {
  if (t <= 0.0) return v;
  // A move of t times the path length changes v only if that distance survives rounding: the
  // new point is v + s (b - v) on the first path segment (geometry::lerp), whose offset is at
  // most t len (1 + 4 eps), and len <= |v, w| + D[w] for any vertex w of v's cell (the §4.3
  // choice minimises that and refinement only shortens it) <= cell diagonal + max D. When the
  // bound is below half the coordinate gap (with a factor 2 to spare) the result is v itself,
  // so the path is not computed. (The SOM's far neighbours in late epochs, where f(G, d) is
  // about 1e-30, are such moves: about 17 % of all adaptations on cha02 with 570 cities.) A node exactly on its city
  // is excluded: that case returns the city's own cell.
  if (t < 1.0 && !(v.p.x == cities_[c].x && v.p.y == cities_[c].y)) {
    const double bound = t * (cell_reach_diag_[v.cell] + field_max_[c]);
    if (2.0 * bound < std::min(half_gap(v.p.x), half_gap(v.p.y))) return v;
  }
  thread_local std::vector<Point> path;
  const double len = approx_node_city_path(v, c, true, &path);
  if (t >= 1.0 || len <= 0.0) return {cities_[c], city_cells_->cell_of(c)};
  double remaining = t * len;
  for (size_t k = 0; k + 1 < path.size(); ++k) {
    const double seg = distance(path[k], path[k + 1]);
    if (remaining <= seg) {
      const Point q = seg > 0 ? geometry::lerp(path[k], path[k + 1], remaining / seg) : path[k + 1];
      // On the first segment q is usually in the node's cell or a few cells away: walk there
      // from the node's cell instead of asking the bucket grid (the same cell; locate_from).
      const int cell = k == 0 ? env_->locator().locate_from(v.cell, q) : env_->locate(q);
      if (cell >= 0) return {q, cell};
      // Rounding put q a hair outside W (segments along an obstacle edge): fall back to the nearer
      // segment end, which is exactly in W (v itself or a map vertex or the city).
      const Point e = remaining < 0.5 * seg ? path[k] : path[k + 1];
      if (k == 0 && remaining < 0.5 * seg) return v;
      return {e, env_->locate(e)};
    }
    remaining -= seg;
  }
  return {cities_[c], city_cells_->cell_of(c)};
}

const std::vector<double>& GeodesicOracle::vertex_row(int w) const {
  // SOM-nm asks for the rows of a node's cell vertices on every node-node query: a computed row
  // is found through a lock-free pointer (rows_ never moves its elements), the lock is taken only
  // to compute a missing one.
  std::call_once(row_once_, [&] { row_ptr_ = std::make_unique<std::atomic<const std::vector<double>*>[]>(V_); });
  if (const std::vector<double>* known = row_ptr_[w].load(std::memory_order_acquire)) return *known;
  std::lock_guard<std::mutex> lock(row_mutex_);
  auto it = rows_.find(w);
  if (it != rows_.end()) return it->second;
  // Dijkstra from map vertex w; its own edges (all visible, no tangency needed at the source).
  const auto& P = env_->partition();
  std::vector<std::pair<int, double>> src;
  VisibilityExpander ex(*env_, cities_, *city_cells_);
  const Point pw = P.point(w);
  ex.from_vertex(
      w, [&](int x) { src.emplace_back(x, distance(pw, P.point(x))); }, [](int) {});
  std::sort(src.begin(), src.end());
  // Vertex values only (§4.4 joins cell vertices): no edge into a city is relaxed, and no
  // predecessor is kept.
  std::vector<double> dist(N_);
  DijkstraScratch scratch;
  dijkstra(w, src, dist.data(), nullptr, scratch, nullptr, true);
  dist.resize(V_);
  const std::vector<double>& row = rows_.emplace(w, std::move(dist)).first->second;
  row_ptr_[w].store(&row, std::memory_order_release);
  return row;
}

double GeodesicOracle::node_node(const Node& a, const Node& b) const {
  const double direct = distance(a.p, b.p);
  if (env_->walker().from_point(a.p, a.cell, b.p) == mesh::Visibility::Visible) return direct;
  // §4.4: min over w1 of C_a, w2 of C_b of |a, w1| + |S(w1, w2)| + |w2, b|.
  const auto& P = env_->partition();
  const std::vector<int>& w2s = P.cell(b.cell).vertices;
  // |w2, b| per vertex of b's cell, once instead of once per w1 (same values, same sums).
  double d2_small[64];
  std::vector<double> d2_big;
  double* d2 = d2_small;
  if (w2s.size() > std::size(d2_small)) {
    d2_big.resize(w2s.size());
    d2 = d2_big.data();
  }
  for (size_t i = 0; i < w2s.size(); ++i) d2[i] = distance(P.point(w2s[i]), b.p);
  double best = kInf;
  for (int w1 : P.cell(a.cell).vertices) {
    const double* row = vertex_row(w1).data();
    const double d1 = distance(a.p, P.point(w1));
    for (size_t i = 0; i < w2s.size(); ++i) best = std::min(best, d1 + row[w2s[i]] + d2[i]);
  }
  return best;
}

double GeodesicOracle::point_city_distance(Point p, int c) const {
  const int cell = env_->locate(p);
  if (cell < 0) throw InputError(fmt::format("point ({}, {}) is outside the free space", p.x, p.y));
  const auto& P = env_->partition();
  // Expanders carry scratch stamps, so each concurrent query leases its own from a pool.
  std::unique_ptr<VisibilityExpander> ex;
  {
    std::lock_guard<std::mutex> lock(pool_mutex_);
    if (!pool_.empty()) {
      ex = std::move(pool_.back());
      pool_.pop_back();
    }
  }
  if (!ex) ex = std::make_unique<VisibilityExpander>(*env_, cities_, *city_cells_);
  const FieldRow D = field_row(c);
  double best = kInf;
  const bool exact = layout_ != FieldLayout::Compact;     // Paths re-sums exact vertex values
  thread_local std::vector<std::pair<double, int>> near;  // Compact: (float-based sum, vertex)
  near.clear();
  // The first segment of a shortest path from p ends at a visible vertex or at c itself.
  ex->from_point(
      p, cell, -1,
      [&](int w) {
        const double sum = distance(p, P.point(w)) + D[w];
        if (exact)
          best = std::min(best, sum);
        else
          near.emplace_back(sum, w);
      },
      [&](int d) {
        if (d == c) best = std::min(best, distance(p, cities_[c]));
      });
  {
    std::lock_guard<std::mutex> lock(pool_mutex_);
    pool_.push_back(std::move(ex));
  }
  if (exact) return best;
  // Compact: a float field value is within 2^-24 relative of the exact one, so the exact minimum
  // is among the sums within 2^-20 of the float-based minimum; those are recomputed exactly.
  double cut = best;
  for (const auto& [sum, w] : near) cut = std::min(cut, sum);
  cut *= 1.0 + 0x1p-20;
  for (const auto& [sum, w] : near)
    if (sum <= cut) best = std::min(best, distance(p, P.point(w)) + exact_vertex_field(c, w));
  return best;
}

double GeodesicOracle::exact_vertex_field(int c, int w) const {
  if (layout_ == FieldLayout::Exact) return field(c, w);
  // The Dijkstra value is the sum along the predecessor chain from the city, added in that
  // order (0 + |c, u1| + |u1, u2| + ...), with the edge lengths computed as the graph did:
  // repeating it gives the same double.
  const PredRow pred = pred_row(c);
  thread_local std::vector<int> chain;
  chain.clear();
  for (int u = w; u >= 0; u = pred[u]) chain.push_back(u);
  if (chain.back() != V_ + c) return kInf;  // not reached
  const auto& P = env_->partition();
  auto point = [&](int u) { return u < V_ ? P.point(u) : cities_[u - V_]; };
  double d = 0.0;
  for (size_t k = chain.size() - 1; k > 0; --k) d += distance(point(chain[k]), point(chain[k - 1]));
  return d;
}

}  // namespace polymtsp::paths
