#pragma once
// Geodesic distances in W (paper §4.1, §4.3, §4.4).
//
// Graph nodes: all map vertices [0, v) and the cities [v, v + n). Edges are visible pairs
// (closed visibility, computed by cone expansion over the convex partition). Out of a reflex
// vertex only segments tangent at that vertex are kept (a shortest path bends only around reflex
// vertices, touching them tangentially); convex vertices and cities are never interior to a
// shortest path, so they are sinks. One Dijkstra per city gives its distance field: the exact
// geodesic distance from the city to every node, with predecessors for the path.
//
// Memory: n (v + n) x 12 bytes for the fields (double distance + int predecessor) plus the edge
// list; above kExactFieldBytes the compact layout (FieldLayout) takes n v x 6 + n^2 x 6 bytes, or
// n v x 2 + n^2 x 6 bytes when no node queries are expected (FieldLayout::Paths).
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "polymtsp/mesh/environment.hpp"
#include "polymtsp/paths/oracle.hpp"
#include "polymtsp/paths/visibility.hpp"

namespace polymtsp::paths {

struct GeodesicStats {
  long long edges = 0;            ///< directed edges stored in the graph
  long long cone_entries = 0;     ///< visibility-index entries (cells seen by reflex vertices and cities)
  double visibility_seconds = 0;  ///< building the visibility graph
  double fields_seconds = 0;      ///< Dijkstra from every city (wall)
  double fields_cpu_seconds = 0;  ///< the same, process CPU seconds (all threads; std::clock)
  int threads = 1;
};

/// Preprocessing stages reported to a ProgressFn, in the order they run. Together they cover the
/// preprocessing of a map problem (problem::Problem::from_input and the GeodesicOracle); only
/// ReadMap is reported by the caller that reads the file (the CLI), before the others.
enum class PreprocessStage {
  ReadMap,          ///< reading and parsing the map file (reported by the caller)
  FreeSpace,        ///< validation, inflation by the robot radius, components, convex partition, locator
  Depot,            ///< the center depot (paper §6)
  GraphEstimate,    ///< the memory check: field bytes and the sampled visibility-graph estimate
  VisibilityGraph,  ///< cities' cells and the tangent visibility edges of every source
  GraphIndex,       ///< the cone index and the graph's edge arrays
  FieldSetup,       ///< allocating the distance fields (and the compact layout's in-lists)
  DistanceFields,   ///< one Dijkstra per city
  FieldChecks,      ///< every city pair connected (from the per-field summaries), the cell diagonals of the move bounds
};

/// Name of a stage as the CLI prints it ("visibility graph").
const char* stage_name(PreprocessStage stage);

/// Progress of a preprocessing stage: `done` of `total` items (sources of the visibility graph,
/// cities' distance fields; 1 for the stages that are one step). Every stage reports 0 done when
/// it starts and total done once when it ends, at most once per whole percent in between, from
/// one thread at a time.
using ProgressFn = std::function<void(PreprocessStage stage, int done, int total)>;

/// Runs body() as one-step stage `stage`: reports (stage, 0, 1) before and (stage, 1, 1) after.
template <class Body>
void run_stage(const ProgressFn& progress, PreprocessStage stage, Body&& body) {
  if (progress) progress(stage, 0, 1);
  body();
  if (progress) progress(stage, 1, 1);
}

/// Size of the visibility graph and its cone index (GeodesicOracle's preprocessing), estimated
/// before building them: the expansions from a deterministic sample of the sources (reflex
/// vertices and cities, evenly spaced in node order) are run and counted, and the counts scaled
/// to all sources. Their growth is super-linear (issue 11 item 14: 2 cities and 1000 tiny holes
/// give 4.3e6 edges and 3.6e7 cones), so the estimate is what refuses a map that cannot fit.
struct GraphEstimate {
  double edges = 0;  ///< directed edges (scaled from the sample)
  double cones = 0;  ///< cone-index entries (scaled from the sample)
  int sampled = 0;   ///< sources expanded for the estimate
  int sources = 0;   ///< all sources (reflex vertices + cities)
  /// Peak bytes while building, in MB: an edge is 16 bytes in the build lists + 16 in the final
  /// edge records + 4 in the compact layout's in-lists, a cone 12 bytes recorded + 12 in the
  /// index (measured peak RSS on the 1000-hole map: 924 MB for 986 MB estimated, with 34 bytes
  /// an edge before the 16-byte records).
  double megabytes() const;
};

/// How the distance fields are stored (the Dijkstra runs in double either way).
/// Exact: a double and an int predecessor per (city, node): n (v + n) x 12 bytes.
/// Compact, when Exact would exceed kExactFieldBytes: the city-city distances stay exact doubles
/// (one triangle, n (n - 1) / 2 x 8 bytes), the predecessors are 16-bit positions in the node's
/// list of reflex in-neighbours (n (v + n) x 2 bytes), and the vertex values, which only the
/// §4.3 approximation reads, are floats (n v x 4 bytes): 6 instead of 12 bytes per pair. So
/// city_distance, city_path and point_city_distance are exactly as in the Exact layout;
/// node_city can differ from it by float rounding (relative 6e-8) of the field values.
/// Paths, when Exact would exceed kExactFieldBytes and the caller asks no node queries (runs whose
/// SolverInfo::node_queries is false: GENIUS, hgs without its SOM seed): Compact without the vertex values,
/// n (n - 1) / 2 x 8 + n (v + n) x 2 bytes (1.0 GB less at 5 000 cities on 50 000 vertices).
/// Every query still answers, exactly as the Exact layout: a vertex value is re-summed along its
/// predecessor chain when read (O(chain length) instead of one load), so node queries are slow.
enum class FieldLayout { Exact, Compact, Paths };

/// Largest Exact fields (bytes): 1 GiB (5 000 cities on 50 000 vertices need 3.3 GB Exact,
/// 1.6 GB Compact). A constant, not the machine's memory, so that plans do not depend on it.
inline constexpr double kExactFieldBytes = 1024.0 * 1024.0 * 1024.0;

/// The layout GeodesicOracle uses for v map vertices and n cities: Exact up to `exact_limit`
/// bytes of Exact fields (default kExactFieldBytes), then Compact, or Paths when `node_queries`
/// is false (Compact and Paths also need every node to have fewer than 65 534 reflex
/// in-neighbours; beyond that the oracle falls back to Exact).
FieldLayout field_layout(int vertices, int cities, bool node_queries = true, double exact_limit = kExactFieldBytes);

/// Bytes of the distance fields in that layout.
double field_bytes(int vertices, int cities, bool node_queries = true, double exact_limit = kExactFieldBytes);

/// Cities must lie in W (CityCells of env). O(samples / sources) of the graph build.
GraphEstimate estimate_graph(const mesh::Environment& env, const std::vector<Point>& cities, int samples = 64);

/// Allocator whose value-less construct() leaves the element uninitialised: resize() of a
/// field array then costs no serial write pass (each Dijkstra writes its whole row, in parallel).
template <class T>
struct UninitAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UninitAllocator<U>;
  };
  UninitAllocator() = default;
  template <class U>
  UninitAllocator(const UninitAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
template <class T>
using FieldArray = std::vector<T, UninitAllocator<T>>;

class GeodesicOracle final : public Oracle {
 public:
  /// Cities must lie in W and be mutually reachable; throws InputError naming the first city that
  /// is outside W or unreachable from city 0. threads <= 0: all hardware threads. layout: how the
  /// fields are stored (default: field_layout(v, n); tests force Compact on small maps).
  GeodesicOracle(const mesh::Environment& env, std::vector<Point> cities, int threads = 0, ProgressFn progress = {},
                 std::optional<FieldLayout> layout = std::nullopt);
  ~GeodesicOracle() override;

  int city_count() const override { return n_; }
  Point city(int i) const override { return cities_[i]; }
  double city_distance(int i, int j) const override;
  std::vector<Point> city_path(int i, int j) const override;
  Node make_node(Point p) const override;
  double node_city(const Node& v, int c) const override;
  Node move_toward_city(const Node& v, int c, double t) const override;
  double node_node(const Node& a, const Node& b) const override;

  /// Exact geodesic distance from any point p of W to city c (visible nodes of p + field of c).
  /// Throws InputError when p is outside W. O(cells seen from p).
  double point_city_distance(Point p, int c) const;

  /// The §4.3 approximate node-city path (p first, city last) and its length; `refine` selects
  /// full refinement ("pa") or the raw cell-vertex path.
  double approx_node_city_path(const Node& v, int c, bool refine, std::vector<Point>* path) const;

  /// One city's distance field, indexable by graph node (vertex id or v + city id): the exact
  /// geodesic distance from the city (float-rounded at vertices in the Compact layout).
  class FieldRow {
   public:
    double operator[](int node) const {
      if (exact_) return exact_[node];
      if (node < V_) return vertex_ ? vertex_[node] : owner_->exact_vertex_field(c_, node);
      const int d = node - V_;
      if (d == c_) return 0.0;
      return d > c_ ? cities_[static_cast<size_t>(c_) * (2 * n_ - c_ - 1) / 2 + (d - c_ - 1)]
                    : cities_[static_cast<size_t>(d) * (2 * n_ - d - 1) / 2 + (c_ - d - 1)];
    }

   private:
    friend class GeodesicOracle;
    const double* exact_ = nullptr;   // Exact layout: the row
    const float* vertex_ = nullptr;   // Compact: vertex values of the row (Paths: none, re-summed by owner_)
    const double* cities_ = nullptr;  // Compact, Paths: the city-city triangle
    const GeodesicOracle* owner_ = nullptr;
    int c_ = 0, V_ = 0, n_ = 0;
  };
  /// The predecessors of one city's field: the node before `node` on its shortest path from the
  /// city (-1 for the city itself and unreached nodes).
  class PredRow {
   public:
    int operator[](int node) const {
      if (exact_) return exact_[node];
      const uint16_t code = code_[node];
      if (code >= kSourceCode) return code == kSourceCode ? source_ : -1;
      return in_from_[in_start_[node] + code];
    }

   private:
    friend class GeodesicOracle;
    static constexpr uint16_t kSourceCode = 0xFFFE;  // the field's city; 0xFFFF: none
    const int* exact_ = nullptr;
    const uint16_t* code_ = nullptr;
    const int* in_start_ = nullptr;
    const int* in_from_ = nullptr;
    int source_ = -1;
  };
  FieldRow field_row(int c) const;
  PredRow pred_row(int c) const;
  /// Distance from city c to graph node (vertex id or v + city id).
  double field(int c, int node) const {
    if (layout_ == FieldLayout::Exact) return dist_[static_cast<size_t>(c) * N_ + node];
    return field_row(c)[node];
  }
  FieldLayout layout() const { return layout_; }
  const GeodesicStats& stats() const { return stats_; }
  const mesh::Environment& environment() const { return *env_; }

 private:
  void build_graph(int threads);
  // The cone index and the CSR edge arrays from the per-source lists (consumed).
  void index_graph(std::vector<std::vector<std::pair<int, double>>> adj, std::vector<std::vector<ConeRecord>> cones);
  void check_connected() const;  // every city pair has a finite distance (throws InputError)
  void build_fields(int threads, FieldLayout layout);
  void allocate_fields(FieldLayout layout);  // sets layout_ (Compact may fall back to Exact)
  struct DijkstraScratch;
  // pred, code (optional): also write each reached node's predecessor / PredRow code (position of
  // pred in in_from_). vertices_only: relax no edge into a city (their entries stay infinite; the
  // vertex values and predecessors are the same, cities being sinks).
  void dijkstra(int source_node, const std::vector<std::pair<int, double>>& source_adj, double* dist, int* pred,
                DijkstraScratch& scratch, uint16_t* code = nullptr, bool vertices_only = false) const;
  void build_in_lists();
  double exact_vertex_field(int c, int w) const;  // the double the Dijkstra computed, in either layout
  void store_compact(int c, const double* dist, const uint16_t* code);
  // field_max_[c] and first_unreached_[c] from the Dijkstra's doubles of field c (`dist`, N_ values).
  void summarise_field(int c, const double* dist);
  bool reaches(int c, int node) const;  // field c has a path to the node
  void build_cell_bounds();
  const std::vector<double>& vertex_row(int w) const;  // lazily computed vertex-vertex distances (§4.4)

  const mesh::Environment* env_;
  std::vector<Point> cities_;
  int V_ = 0, n_ = 0, N_ = 0;
  std::unique_ptr<CityCells> city_cells_;
  std::vector<Point> node_points_;              // coordinates of graph nodes (vertices, then cities)
  std::unique_ptr<VisibilityIndex> vis_index_;  // cones of reflex vertices and cities, per cell
  std::vector<int> adj_start_;
  std::vector<int> adj_relay_end_;   // per node: end of its reflex targets in adj_ (sinks follow)
  std::vector<int> adj_vertex_end_;  // per node: end of its vertex targets (the city sinks follow)
  // One record per edge (16 bytes), so a Dijkstra's scan of a row reads one stream: the target
  // and length, and (Compact) the edge's position in its target's in-list (build_in_lists).
  struct Edge {
    double len = 0;
    int to = 0;
    uint16_t in_pos = 0;
  };
  std::vector<Edge> adj_;
  FieldLayout layout_ = FieldLayout::Exact;
  FieldArray<double> dist_;           // Exact: n x N
  FieldArray<int> pred_;              // Exact: n x N
  FieldArray<float> vdist_;           // Compact: n x V
  FieldArray<double> city_tri_;       // Compact, Paths: city pairs i < j, row-major triangle
  FieldArray<uint16_t> pcode_;        // Compact, Paths: n x N PredRow codes
  std::vector<int> first_unreached_;  // per field c: the smallest city d > c it does not reach, or -1
  std::vector<int> in_start_;         // Compact, Paths: CSR of every node's reflex in-neighbours (ascending)
  std::vector<int> in_from_;
  // Bounds for skipping moves that round to nothing (move_toward_city): the largest finite
  // vertex value of each city's field (world units), and each cell's bounding-box diagonal
  // (world units; infinity when a vertex of the cell is not reachable from the cities).
  std::vector<double> field_max_;
  std::vector<double> cell_reach_diag_;
  GeodesicStats stats_;
  ProgressFn progress_;
  mutable std::mutex row_mutex_, pool_mutex_;
  mutable std::vector<std::unique_ptr<VisibilityExpander>> pool_;
  mutable std::unordered_map<int, std::vector<double>> rows_;
  mutable std::once_flag row_once_;
  mutable std::unique_ptr<std::atomic<const std::vector<double>*>[]> row_ptr_;  // rows_[w] once computed
};

}  // namespace polymtsp::paths
