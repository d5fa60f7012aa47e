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
// Memory: n (v + n) x 12 bytes for the fields plus the edge list.
#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include "polymtsp/mesh/environment.hpp"
#include "polymtsp/paths/oracle.hpp"
#include "polymtsp/paths/visibility.hpp"

namespace polymtsp::paths {

struct GeodesicStats {
  long long edges = 0;            ///< directed edges stored in the graph
  long long cone_entries = 0;     ///< visibility-index entries (cells seen by reflex vertices and cities)
  double visibility_seconds = 0;  ///< building the visibility graph
  double fields_seconds = 0;      ///< Dijkstra from every city
  int threads = 1;
};

/// Preprocessing stages reported to a ProgressFn.
enum class PreprocessStage { VisibilityGraph, DistanceFields };

/// Progress of a preprocessing stage: `done` of `total` items (sources of the visibility graph,
/// cities' distance fields). Called at most once per whole percent, from one thread at a time.
using ProgressFn = std::function<void(PreprocessStage stage, int done, int total)>;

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
  /// Peak bytes while building, in MB: an edge is 16 bytes in the build lists + 12 in the final
  /// arrays, a cone 12 bytes recorded + 12 in the index (measured peak RSS on the 1000-hole map:
  /// 924 MB for 986 MB estimated).
  double megabytes() const;
};

/// Cities must lie in W (CityCells of env). O(samples / sources) of the graph build.
GraphEstimate estimate_graph(const mesh::Environment& env, const std::vector<Point>& cities, int samples = 64);

class GeodesicOracle final : public Oracle {
 public:
  /// Cities must lie in W and be mutually reachable; throws InputError naming the first city that
  /// is outside W or unreachable from city 0. threads <= 0: all hardware threads.
  GeodesicOracle(const mesh::Environment& env, std::vector<Point> cities, int threads = 0, ProgressFn progress = {});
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

  /// Distance from city c to graph node (vertex id or v + city id).
  double field(int c, int node) const { return dist_[static_cast<size_t>(c) * N_ + node]; }
  const GeodesicStats& stats() const { return stats_; }
  const mesh::Environment& environment() const { return *env_; }

 private:
  void build_graph(int threads);
  void build_fields(int threads);
  void build_move_bounds();
  void dijkstra(int source_node, const std::vector<std::pair<int, double>>& source_adj, double* dist, int* pred,
                std::vector<std::pair<double, int>>& heap) const;
  const std::vector<double>& vertex_row(int w) const;  // lazily computed vertex-vertex distances (§4.4)

  const mesh::Environment* env_;
  std::vector<Point> cities_;
  int V_ = 0, n_ = 0, N_ = 0;
  std::unique_ptr<CityCells> city_cells_;
  std::vector<Point> node_points_;              // coordinates of graph nodes (vertices, then cities)
  std::unique_ptr<VisibilityIndex> vis_index_;  // cones of reflex vertices and cities, per cell
  std::vector<int> adj_start_;
  std::vector<int> adj_to_;
  std::vector<double> adj_len_;
  std::vector<double> dist_;  // n x N
  std::vector<int> pred_;     // n x N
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
