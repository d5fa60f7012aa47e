#include "polymtsp/problem/solution.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "polymtsp/geometry/clearance.hpp"
#include "polymtsp/geometry/error.hpp"
#include "polymtsp/geometry/geos_context.hpp"
#include "polymtsp/geometry/point_map.hpp"

namespace polymtsp::problem {

double Solution::max_length() const {
  double m = 0;
  for (const Tour& t : tours) m = std::max(m, t.length);
  return m;
}

double Solution::total_length() const {
  double s = 0;
  for (const Tour& t : tours) s += t.length;
  return s;
}

double Solution::cq() const {
  const size_t k = tours.size();
  if (k < 2) return 0.0;
  const double mean = total_length() / static_cast<double>(k);
  if (mean <= 0) return 0.0;
  double var = 0;
  for (const Tour& t : tours) var += (t.length - mean) * (t.length - mean);
  return std::sqrt(var / static_cast<double>(k - 1)) / mean;
}

double Solution::max_time() const {
  double m = 0;
  for (const Tour& t : tours) m = std::max(m, t.time);
  return m;
}

namespace {

// One robot's tour: exact leg lengths summed in route order, exact shortest paths joined.
Tour build_tour(const Problem& pr, const std::vector<int>& cities, const solvers::RobotSpec& r) {
  const auto& o = pr.oracle();
  Tour t;
  t.cities = cities;
  double len = 0;
  t.path.push_back(pr.oracle_points()[r.start]);
  int prev = r.start;
  auto append = [&](int next) {
    len += o.city_distance(prev, next);
    const auto seg = o.city_path(prev, next);
    t.path.insert(t.path.end(), seg.begin() + 1, seg.end());
    prev = next;
  };
  for (int c : cities) append(c);
  if (!r.open() && (!cities.empty() || r.end != r.start))
    append(r.end);
  else if (!r.open())
    t.path.push_back(pr.oracle_points()[r.start]);  // a closed tour without goals: [start, start]
  t.length = len * pr.scale();
  t.time = t.length / r.speed;
  return t;
}

}  // namespace

Solution build_solution(const Problem& pr, const std::vector<std::vector<int>>& tours,
                        const std::vector<solvers::RobotSpec>& fleet) {
  if (fleet.size() != tours.size())
    throw std::invalid_argument(fmt::format("build_solution: {} tours for a fleet of {}", tours.size(), fleet.size()));
  Solution s;
  for (size_t r = 0; r < tours.size(); ++r) s.tours.push_back(build_tour(pr, tours[r], fleet[r]));
  return s;
}

Solution build_solution(const Problem& pr, const std::vector<std::vector<int>>& tours) {
  return build_solution(pr, tours, pr.robot_specs(static_cast<int>(tours.size())));
}

namespace {

Validation fail(ValidationStatus st, std::string d) { return Validation{st, std::move(d)}; }

// Every goal 1..goal_count() in exactly one tour, no other id.
Validation check_assignment(const Problem& pr, const Solution& s) {
  const int goals = pr.goal_count();
  std::vector<int> seen(goals + 1, -1);
  for (size_t r = 0; r < s.tours.size(); ++r)
    for (int c : s.tours[r].cities) {
      if (c <= 0 || c > goals) return fail(ValidationStatus::BadCity, fmt::format("tour {} holds bad city id {}", r, c));
      if (seen[c] >= 0)
        return fail(ValidationStatus::CityVisitedTwice,
                    fmt::format("city {} visited by tours {} and {}", pr.input_index(c), seen[c], r));
      seen[c] = static_cast<int>(r);
    }
  for (int c = 1; c <= goals; ++c)
    if (seen[c] < 0) return fail(ValidationStatus::CityMissing, fmt::format("city {} is not visited", pr.input_index(c)));
  return {};
}

// The path's first and last points are the robot's start and end (see Tour::path).
Validation check_ends(const Problem& pr, const Tour& t, const solvers::RobotSpec& rs, size_t r) {
  const auto& pts = pr.oracle_points();
  const bool starts = !t.path.empty() && geometry::same_coordinates(t.path.front(), pts[rs.start]);
  if (rs.closed()) {
    if (t.path.size() < 2 || !starts || !geometry::same_coordinates(t.path.back(), pts[rs.start]))
      return fail(ValidationStatus::PathNotClosed,
                  fmt::format("tour {} path does not start and end at {}", r, rs.start == 0 ? "the depot" : "its start"));
    return {};
  }
  if (!starts) return fail(ValidationStatus::WrongStart, fmt::format("tour {} path does not start at its robot's start", r));
  const int end = rs.open() ? (t.cities.empty() ? rs.start : t.cities.back()) : rs.end;
  if (!geometry::same_coordinates(t.path.back(), pts[end]) || (!rs.open() && t.path.size() < 2))
    return fail(ValidationStatus::WrongEnd,
                fmt::format("tour {} path does not end at {}", r, rs.open() ? "its last goal (open route)" : "its robot's end"));
  return {};
}

// The path passes through the tour's cities in order (exact coordinates).
Validation check_visits(const Problem& pr, const Tour& t, size_t r) {
  const auto& pts = pr.oracle_points();
  size_t pos = 0;
  for (int c : t.cities) {
    while (pos < t.path.size() && !geometry::same_coordinates(t.path[pos], pts[c])) ++pos;
    if (pos == t.path.size())
      return fail(ValidationStatus::PathMissesCity, fmt::format("tour {} path misses city {}", r, pr.input_index(c)));
  }
  return {};
}

// The original map grown by the robot radius (every segment at distance >= r - tolerance of
// its edges), when there is a map.
struct OriginalCheck {
  std::optional<geometry::BoundaryIndex> index;
  double radius = 0, tol = 0;
  explicit OriginalCheck(const Problem& pr) {
    if (const geometry::Domain* d = pr.original_domain()) {
      index.emplace(*d);
      radius = d->effective_radius(pr.robot_radius() / pr.scale());
      tol = geometry::clearance_tolerance(radius, d->resolution());
    }
  }
  Validation check(const Problem& pr, const Tour& t, size_t r) const {
    if (!index) return {};
    const geometry::PathCheck c = index->check_path(t.path, radius - tol, tol);
    if (c.ok()) return {};
    const Point a = t.path[c.segment], b = t.path[std::min(c.segment + 1, t.path.size() - 1)];
    const std::string seg = fmt::format("tour {} segment ({}, {})-({}, {})", r, a.x, a.y, b.x, b.y);
    const std::string ring = c.ring >= 0 ? geometry::ring_name(c.ring) : "the border";
    if (c.status == geometry::PathCheck::Status::TooClose)
      return fail(ValidationStatus::ClearanceBelowRadius,
                  fmt::format("{} comes within {} of {} of the original map (robot radius {})", seg, c.distance * pr.scale(),
                              ring, pr.robot_radius()));
    return fail(
        ValidationStatus::PathLeavesFreeSpace,
        fmt::format("{} {} {} of the original map", seg,
                    c.status == geometry::PathCheck::Status::Crosses ? "crosses" : "runs outside the free space at", ring));
  }
};

// Segments inside the inflated free space; reported length and time equal the path's.
Validation check_length(const Problem& pr, const Tour& t, const solvers::RobotSpec& rs, size_t r) {
  double len = 0;
  for (size_t i = 0; i + 1 < t.path.size(); ++i) {
    len += pr.oracle().segment_length(t.path[i], t.path[i + 1]);
    if (pr.environment() && !pr.environment()->visible(t.path[i], t.path[i + 1]))
      return fail(ValidationStatus::PathLeavesFreeSpace, fmt::format("tour {} segment ({}, {})-({}, {}) leaves the free space", r,
                                                                     t.path[i].x, t.path[i].y, t.path[i + 1].x, t.path[i + 1].y));
  }
  len *= pr.scale();
  if (std::abs(len - t.length) > 1e-9 * std::max(1.0, t.length))
    return fail(ValidationStatus::LengthMismatch, fmt::format("tour {} reports length {} but its path is {}", r, t.length, len));
  const double time = len / rs.speed;
  if (std::abs(time - t.time) > 1e-9 * std::max(1.0, t.time))
    return fail(ValidationStatus::TimeMismatch,
                fmt::format("tour {} reports time {} but its path takes {} at speed {}", r, t.time, time, rs.speed));
  return {};
}

}  // namespace

Validation validate(const Problem& pr, const Solution& s, const std::vector<solvers::RobotSpec>& fleet) {
  if (s.tours.size() != fleet.size())
    return fail(ValidationStatus::WrongTourCount, fmt::format("{} tours for {} robots", s.tours.size(), fleet.size()));
  if (Validation v = check_assignment(pr, s); !v.ok()) return v;
  const OriginalCheck original(pr);
  for (size_t r = 0; r < s.tours.size(); ++r) {
    const Tour& t = s.tours[r];
    for (Validation v : {check_ends(pr, t, fleet[r], r), check_visits(pr, t, r)})
      if (!v.ok()) return v;
    if (Validation v = original.check(pr, t, r); !v.ok()) return v;
    if (Validation v = check_length(pr, t, fleet[r], r); !v.ok()) return v;
  }
  for (size_t r = 0; r < s.tours.size(); ++r)
    if (over_length_limit(s.tours[r].length, fleet[r].max_length))
      return fail(ValidationStatus::OverLengthLimit,
                  fmt::format("tour {} length {} exceeds its max_length {}", r, s.tours[r].length, fleet[r].max_length));
  return {};
}

Validation validate(const Problem& pr, const Solution& s, int k) {
  if (static_cast<int>(s.tours.size()) != k || (pr.has_fleet() && k != static_cast<int>(pr.fleet().size())))
    return fail(ValidationStatus::WrongTourCount,
                fmt::format("{} tours for {} robots", s.tours.size(), pr.has_fleet() ? pr.fleet().size() : size_t(k)));
  return validate(pr, s, pr.robot_specs(k));
}

bool over_length_limit(double length, double max_length) { return length > max_length * (1 + 1e-9); }

std::string over_limit_message(const Problem& pr, const Solution& s, const std::vector<solvers::RobotSpec>& fleet,
                               const std::string& unit) {
  for (size_t r = 0; r < s.tours.size() && r < fleet.size(); ++r)
    if (over_length_limit(s.tours[r].length, fleet[r].max_length)) {
      const std::string u = unit.empty() ? "" : " " + unit;
      const double len = s.tours[r].length, limit = fleet[r].max_length;
      return fmt::format("{} route {}{} exceeds its max_length {}{} by {:.6g}{}", pr.robot_label(static_cast<int>(r)),
                         format_apart(len, limit), u, format_apart(limit, len), u, len - limit, u);
    }
  return "";
}

namespace {
// MST of cities without a map in O(m log m): the Euclidean MST is a subgraph of the Delaunay
// triangulation, and any metric that grows with the Euclidean distance (EUC_2D, and the rounded
// TSPLIB metrics) orders the edges alike, so Kruskal over the Delaunay edges weighted by the
// oracle is exact. Edges between lexicographic neighbours are added so that duplicate and
// collinear points (no Delaunay triangles) stay connected. (Prim over all pairs took O(m^2):
// 10^10 distances for 10^5 cities.)
double delaunay_mst(const paths::Oracle& o, const std::vector<Point>& pts) {
  const int m = static_cast<int>(pts.size());
  std::vector<int> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return std::tie(pts[a].x, pts[a].y, a) < std::tie(pts[b].x, pts[b].y, b); });
  std::vector<std::pair<int, int>> edges;
  for (int i = 0; i + 1 < m; ++i) edges.emplace_back(order[i], order[i + 1]);
  GEOSContextHandle_t h = geometry::geos_context();
  geometry::PointMap<int> id;
  std::vector<GEOSGeometry*> gpts;
  for (int i = 0; i < m; ++i)
    if (id.emplace(pts[i], i).second) gpts.push_back(GEOSGeom_createPointFromXY_r(h, pts[i].x, pts[i].y));
  geometry::GeosGeom mp(GEOSGeom_createCollection_r(h, GEOS_MULTIPOINT, gpts.data(), static_cast<unsigned>(gpts.size())));
  geometry::GeosGeom dt(GEOSDelaunayTriangulation_r(h, mp.get(), 0.0, 1));  // edges only
  for (int g = 0; dt && g < GEOSGetNumGeometries_r(h, dt.get()); ++g) {
    const GEOSCoordSequence* s = GEOSGeom_getCoordSeq_r(h, GEOSGetGeometryN_r(h, dt.get(), g));
    Point a, b;
    if (!s || !GEOSCoordSeq_getXY_r(h, s, 0, &a.x, &a.y) || !GEOSCoordSeq_getXY_r(h, s, 1, &b.x, &b.y)) continue;
    const auto ia = id.find(a), ib = id.find(b);
    if (ia != id.end() && ib != id.end()) edges.emplace_back(ia->second, ib->second);
  }
  std::vector<std::pair<double, size_t>> by_length(edges.size());
  for (size_t e = 0; e < edges.size(); ++e) by_length[e] = {o.city_distance(edges[e].first, edges[e].second), e};
  std::sort(by_length.begin(), by_length.end());
  std::vector<int> parent(m);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  double mst = 0;
  for (const auto& [len, e] : by_length) {
    const int a = root(edges[e].first), b = root(edges[e].second);
    if (a == b) continue;
    parent[a] = b;
    mst += len;
  }
  return mst;
}
}  // namespace

double lower_bound(const Problem& pr, int k) {
  const auto& o = pr.oracle();
  const int m = pr.goal_count() + 1;  // the depot and the goals (a fleet's terminals are not visited)
  double radial = 0;
  for (int c = 1; c < m; ++c) radial = std::max(radial, 2 * o.city_distance(0, c));
  // Without a map: the Delaunay MST, up to kDelaunayMstLimit cities (GEOS triangulates 10^5
  // points in 2 s, more than a short --time-limit allows); beyond that only the radial bound.
  constexpr int kDelaunayMstLimit = 20000;
  if (!pr.has_map()) {
    const double mst = m <= kDelaunayMstLimit
                           ? delaunay_mst(o, std::vector<Point>(pr.oracle_points().begin(), pr.oracle_points().begin() + m))
                           : 0.0;
    return std::max(radial, mst / std::max(k, 1)) * pr.scale();
  }
  // Prim's MST on the complete exact-distance graph (m is bounded by the distance fields' memory).
  std::vector<double> best(m, INFINITY);
  std::vector<char> in(m, 0);
  best[0] = 0;
  double mst = 0;
  for (int it = 0; it < m; ++it) {
    int u = -1;
    for (int v = 0; v < m; ++v)
      if (!in[v] && (u < 0 || best[v] < best[u])) u = v;
    in[u] = 1;
    mst += best[u];
    for (int v = 0; v < m; ++v)
      if (!in[v]) best[v] = std::min(best[v], o.city_distance(u, v));
  }
  return std::max(radial, mst / std::max(k, 1)) * pr.scale();
}

}  // namespace polymtsp::problem

namespace polymtsp::problem {

namespace {

// Beyond this many goals without a map the O(goals^2) MST' is skipped (as the uniform bound
// skips its Delaunay MST beyond 20 000 cities).
constexpr int kFleetMstLimit = 20000;

// MST' of the fleet bound (header): Prim over the goals 1..n and the merged terminal node R.
// O(n^2 + n x terminals).
double merged_terminal_mst(const Problem& pr, const std::vector<int>& terminals) {
  const auto& o = pr.oracle();
  const int n = pr.goal_count();
  std::vector<double> to_root(n + 1, INFINITY);
  for (int g = 1; g <= n; ++g)
    for (int t : terminals) to_root[g] = std::min(to_root[g], o.city_distance(t, g));
  // Node 0 is R; nodes 1..n the goals.
  std::vector<double> best(n + 1, INFINITY);
  std::vector<char> in(n + 1, 0);
  best[0] = 0;
  double mst = 0;
  for (int it = 0; it <= n; ++it) {
    int u = -1;
    for (int v = 0; v <= n; ++v)
      if (!in[v] && (u < 0 || best[v] < best[u])) u = v;
    in[u] = 1;
    mst += best[u];
    for (int v = 1; v <= n; ++v) {
      if (in[v]) continue;
      const double d = u == 0 ? to_root[v] : std::min(o.city_distance(u, v), to_root[u] + to_root[v]);
      best[v] = std::min(best[v], d);
    }
  }
  return mst;
}

}  // namespace

double lower_bound(const Problem& pr, const std::vector<solvers::RobotSpec>& fleet) {
  if (solvers::is_uniform(fleet)) return lower_bound(pr, static_cast<int>(fleet.size()));
  const auto& o = pr.oracle();
  const double scale = pr.scale();
  double bound = 0, speeds = 0;
  std::vector<int> terminals;
  for (const solvers::RobotSpec& r : fleet) {
    bound = std::max(bound, solvers::route_time(o, scale, r, {}));
    speeds += r.speed;
    terminals.push_back(r.start);
    if (!r.open()) terminals.push_back(r.end);
  }
  std::sort(terminals.begin(), terminals.end());
  terminals.erase(std::unique(terminals.begin(), terminals.end()), terminals.end());
  for (int g = 1; g <= pr.goal_count(); ++g) {
    double alone = INFINITY;
    for (const solvers::RobotSpec& r : fleet) alone = std::min(alone, solvers::route_time(o, scale, r, {g}));
    bound = std::max(bound, alone);
  }
  if (pr.has_map() || pr.goal_count() <= kFleetMstLimit)
    bound = std::max(bound, merged_terminal_mst(pr, terminals) * scale / speeds);
  return bound;
}

}  // namespace polymtsp::problem
