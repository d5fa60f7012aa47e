#include "polymtsp/problem/problem.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/geometry/geos_context.hpp"
#include "polymtsp/geometry/local_frame.hpp"
#include "polymtsp/paths/geodesic_oracle.hpp"
#include "polymtsp/problem/solution.hpp"

namespace polymtsp::problem {

Problem::Problem(Problem&&) noexcept = default;
Problem& Problem::operator=(Problem&&) noexcept = default;
Problem::~Problem() = default;

namespace {
double parse_double(std::string_view s, const std::string& what) {
  double v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v)) throw InputError(fmt::format("bad {}: '{}'", what, s));
  return v;
}
// Euclidean instances' "center": the mean of the cities (there is no W to take a centroid of).
Point cities_centroid(const std::vector<Point>& cities) {
  Point s{0, 0};
  for (const Point& c : cities) s = s + c;
  return (1.0 / static_cast<double>(cities.size())) * s;
}
}  // namespace

void parse_depot(const std::string& text, ProblemOptions& opt) {
  if (text == "center" || text == "centre") {
    opt.depot = DepotRule::Center;
  } else if (text.rfind("city:", 0) == 0) {
    const std::string_view s = std::string_view(text).substr(5);
    int v = -1;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size() || v < 0)
      throw InputError(fmt::format("bad --depot '{}': expected city:I with I >= 0", text));
    opt.depot = DepotRule::InputCity;
    opt.depot_city = v;
  } else {
    const size_t comma = text.find(',');
    if (comma == std::string::npos) throw InputError(fmt::format("bad --depot '{}': expected center, X,Y or city:I", text));
    opt.depot = DepotRule::Point;
    opt.depot_point = {parse_double(std::string_view(text).substr(0, comma), "--depot x"),
                       parse_double(std::string_view(text).substr(comma + 1), "--depot y")};
  }
}

namespace {

// W's bounding box (map units).
geometry::BoundingBox domain_box(const geometry::Domain& d) {
  geometry::BoundingBox b;
  b.add({d.min_x(), d.min_y()});
  b.add({d.max_x(), d.max_y()});
  return b;
}

// Area centroid of W, summed over the convex cells (triangle fans).
Point area_centroid(const mesh::Environment& env) {
  const auto& P = env.partition();
  double cx = 0, cy = 0, area = 0;
  for (int c = 0; c < P.cell_count(); ++c) {
    const auto pts = P.cell_points(c);
    for (size_t i = 1; i + 1 < pts.size(); ++i) {
      const double t = 0.5 * geometry::cross(pts[i] - pts[0], pts[i + 1] - pts[0]);
      cx += t * (pts[0].x + pts[i].x + pts[i + 1].x) / 3.0;
      cy += t * (pts[0].y + pts[i].y + pts[i + 1].y) / 3.0;
    }
    area += P.cell_area(c);
  }
  return {cx / area, cy / area};
}

Point project_on_segment(Point p, Point a, Point b) {
  const Point ab = b - a;
  const double len2 = geometry::dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(geometry::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return {a.x + t * ab.x, a.y + t * ab.y};
}

// Calls f(a, b) for every edge of every ring of d.
template <class F>
void for_each_edge(const geometry::Domain& d, F&& f) {
  auto ring = [&](const geometry::Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) f(r[i], r[(i + 1) % r.size()]);
  };
  ring(d.border());
  for (const auto& h : d.holes()) ring(h);
}

// Distance from p to the nearest edge of W's rings: p's clearance when p is in W. O(v).
double clearance(const geometry::Domain& d, Point p) {
  double best = INFINITY;
  for_each_edge(d, [&](Point a, Point b) { best = std::min(best, geometry::distance(p, project_on_segment(p, a, b))); });
  return best;
}

// The paper's rule (§6): the point of W nearest c. c itself when strictly inside W; else the
// nearest of the convex cells' nearest points (W is their union; outside a convex cell that is
// the nearest point of its edges), O(cell vertices), stepped towards the cell's vertex mean by
// the smallest fraction (10^-6, 10^-5, ...) whose rounded result is strictly inside W (every
// point between them is interior). (An earlier grid search around c needed up to 6.4e7 point
// locations when only a thin sliver of W was near it: fuzz_detect timed out.)
Point nearest_free_point(const mesh::Environment& env, Point c) {
  const auto& d = env.domain();
  if (d.locate(c) == geometry::PointLocation::Inside) return c;
  const auto& P = env.partition();
  double best = INFINITY;
  int best_cell = -1;
  Point nearest{};
  for (int cell = 0; cell < P.cell_count(); ++cell) {
    const auto pts = P.cell_points(cell);
    for (size_t i = 0; i < pts.size(); ++i) {
      const Point q = project_on_segment(c, pts[i], pts[(i + 1) % pts.size()]);
      const double dq = geometry::distance(q, c);
      if (dq < best) {  // strict: the first cell and edge win ties (deterministic)
        best = dq;
        best_cell = cell;
        nearest = q;
      }
    }
  }
  if (best_cell >= 0) {
    const auto pts = P.cell_points(best_cell);
    Point inner{0, 0};
    for (const Point& p : pts) inner = {inner.x + p.x / pts.size(), inner.y + p.y / pts.size()};
    for (double f = 1e-6; f <= 1.0; f *= 10) {
      const Point q = geometry::lerp(nearest, inner, f);
      if (d.locate(q) == geometry::PointLocation::Inside) return q;
    }
  }
  throw InputError("no free-space point found near the centre of the map");
}

// The point nearest c among the points of W within `reach` of c whose clearance is at least r,
// if any. W is cut to the square of half-side reach + 2 r around c (the cut's own edges are then
// more than 2 r from every point within reach: nothing changes there, and the buffer below
// costs a fraction of one over all of W: 0.45 s on the 4688 vertices of cha04), eroded by a GEOS
// round buffer of kErosion r (8 segments per quarter circle: each chord of a rounded corner
// stays at kErosion cos(pi/32) r >= 1.015 r from the walls), and GEOS gives its point nearest
// c (c itself when inside). The result is checked against W itself: strictly inside, clearance
// >= r by ring-edge projection.
std::optional<Point> nearest_point_with_clearance(const geometry::Domain& d, Point c, double r, double reach) {
  constexpr double kErosion = 1.02;
  GEOSContextHandle_t h = geometry::geos_context();
  const double half = reach + 2 * r;
  const geometry::GeosGeom w = d.to_geos();
  const geometry::GeosGeom square(GEOSGeom_createRectangle_r(h, c.x - half, c.y - half, c.x + half, c.y + half));
  if (!w || !square) return std::nullopt;
  const geometry::GeosGeom near_c(GEOSIntersection_r(h, w.get(), square.get()));
  if (!near_c || GEOSisEmpty_r(h, near_c.get()) == 1) return std::nullopt;
  const geometry::GeosGeom deep(
      GEOSBufferWithStyle_r(h, near_c.get(), -kErosion * r, 8, GEOSBUF_CAP_ROUND, GEOSBUF_JOIN_ROUND, 5.0));
  if (!deep || GEOSisEmpty_r(h, deep.get()) == 1) return std::nullopt;
  const geometry::GeosGeom at_c(GEOSGeom_createPointFromXY_r(h, c.x, c.y));
  GEOSCoordSequence* pair = at_c ? GEOSNearestPoints_r(h, deep.get(), at_c.get()) : nullptr;
  if (!pair) return std::nullopt;
  Point q{};
  const bool got = GEOSCoordSeq_getXY_r(h, pair, 0, &q.x, &q.y) == 1;  // the point on `deep`
  GEOSCoordSeq_destroy_r(h, pair);
  if (!got || !(geometry::distance(q, c) <= reach) || d.locate(q) != geometry::PointLocation::Inside || clearance(d, q) < r)
    return std::nullopt;
  return q;
}

}  // namespace

Point center_depot(const mesh::Environment& env) {
  const auto& d = env.domain();
  const Point centroid = area_centroid(env);
  const Point p0 = nearest_free_point(env, centroid);
  const double diag = domain_box(d).diagonal();
  const double want = kDepotClearance * diag;
  if (clearance(d, p0) >= want) return p0;
  // Near a wall (the centroid in or next to an obstacle): the nearest point with the wanted
  // clearance, else with half, a quarter, ... of it, as long as it stays within kDepotReach of
  // the diagonal beyond p0 ("nearby"). At most kDepotClearanceHalvings + 1 buffers of W.
  const double reach = geometry::distance(p0, centroid) + kDepotReach * diag;
  double r = want;
  for (int level = 0; level <= kDepotClearanceHalvings; ++level, r /= 2) {
    if (const auto q = nearest_point_with_clearance(d, centroid, r, reach)) return *q;
  }
  return p0;
}

double memory_limit_mb() {
  if (const char* env = std::getenv("POLYMTSP_MEMORY_LIMIT_MB"); env && *env) {
    // The whole text must be the number: a typo such as "2G" would otherwise fall back to the
    // default limit unnoticed (or read as 2).
    char* end = nullptr;
    const double v = std::strtod(env, &end);
    if (end == env || *end != '\0' || !(v > 0) || !std::isfinite(v))
      throw InputError(fmt::format("POLYMTSP_MEMORY_LIMIT_MB must be a positive number of megabytes, got '{}'", env));
    return v;
  }
  // Default: half of the physical memory.
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && page > 0) return 0.5 * static_cast<double>(pages) * static_cast<double>(page) / (1024.0 * 1024.0);
  return 4096.0;
}

std::string format_apart(double x, double other) {
  for (int digits = 6; digits <= 17; ++digits) {
    std::string a = fmt::format("{:.{}g}", x, digits);
    if (a != fmt::format("{:.{}g}", other, digits)) return a;
  }
  return fmt::format("{}", x);
}

std::string format_megabytes(double mb) { return mb >= 100 ? fmt::format("{:.0f}", mb) : fmt::format("{:.3g}", mb); }

std::string over_memory_limit(double limit_mb) {
  return fmt::format("above the limit of {} MB (set POLYMTSP_MEMORY_LIMIT_MB to change it)", format_megabytes(limit_mb));
}

namespace {

// Checks the cities' coordinates and count (before any geometry: a NaN city would poison it).
void check_cities(const ProblemInput& in) {
  const auto& cities = in.cities;
  for (size_t i = 0; i < cities.size(); ++i)
    if (!geometry::acceptable_coordinates(cities[i])) {
      const Point at = cities[i] + in.origin;  // as the user wrote it
      throw InputError(fmt::format("{} has a non-finite or huge coordinate ({}, {})", city_name(in, i), at.x, at.y));
    }
  if (cities.empty())
    throw InputError(in.source.empty() ? std::string("cities: empty") : fmt::format("{}: no cities", in.source));
}

// The depot rule with Default resolved (maps: Center; Euclidean instances: the first city).
struct DepotChoice {
  DepotRule rule = DepotRule::Center;
  int city = 0;   ///< for InputCity
  Point point{};  ///< for Point, local frame
  Point given{};  ///< for Point, as the user wrote it (messages)
};

DepotChoice resolve_depot(const ProblemInput& in, const ProblemOptions& opt) {
  DepotChoice dc;
  dc.rule = opt.depot;
  if (dc.rule == DepotRule::Default) dc.rule = in.has_map ? DepotRule::Center : DepotRule::InputCity;
  dc.city = opt.depot == DepotRule::Default ? 0 : opt.depot_city;
  dc.given = opt.depot_point;
  dc.point = opt.depot_point - in.origin;
  if (dc.rule == DepotRule::InputCity && (dc.city < 0 || dc.city >= static_cast<int>(in.cities.size())))
    throw InputError(fmt::format("--depot city:{} does not exist ({} cities, 0-based)", dc.city, in.cities.size()));
  // As for the cities: a NaN or far depot point would poison the geometry (and, on an instance,
  // the solvers' arithmetic: a depot at 1e300 overflowed the squared lengths).
  if (dc.rule == DepotRule::Point && !(geometry::acceptable_coordinates(dc.given) && geometry::acceptable_coordinates(dc.point)))
    throw InputError(fmt::format("depot ({}, {}) has a non-finite or huge coordinate (limit {:g} map units)", dc.given.x,
                                 dc.given.y, geometry::kMaxCoordinate));
  return dc;
}

// Which free-space component is the depot's? Center: the largest; otherwise the one containing it.
size_t depot_component(const std::vector<geometry::Domain>& comps, const ProblemInput& in, const DepotChoice& dc) {
  if (dc.rule == DepotRule::Center) return 0;
  const Point anchor = dc.rule == DepotRule::Point ? dc.point : in.cities[dc.city];
  for (size_t k = 0; k < comps.size(); ++k)
    if (comps[k].locate(anchor) != geometry::PointLocation::Outside) return k;
  if (dc.rule == DepotRule::Point)
    throw InputError(fmt::format("depot ({}, {}) is outside the free space", dc.given.x, dc.given.y));
  const Point at = anchor + in.origin;
  throw InputError(fmt::format("depot {} at ({}, {}) is outside the free space", city_name(in, dc.city), at.x, at.y));
}

// Every city must lie in the depot's component `env` (= comps[chosen]); names the first that does not.
void check_cities_reachable(const mesh::Environment& env, const std::vector<geometry::Domain>& comps, size_t chosen,
                            const ProblemInput& in, double radius) {
  const auto& cities = in.cities;
  for (size_t i = 0; i < cities.size(); ++i) {
    if (env.locate(cities[i]) >= 0) continue;  // O(1) bucket grid; the slow scan only names the error
    const Point at = cities[i] + in.origin;
    const std::string city = city_name(in, i);
    for (size_t k = 0; k < comps.size(); ++k)
      if (k != chosen && comps[k].locate(cities[i]) != geometry::PointLocation::Outside)
        throw InputError(
            fmt::format("{} at ({}, {}) is not reachable from the depot (separate free-space component)", city, at.x, at.y));
    if (radius > 0)
      throw InputError(
          fmt::format("{} at ({}, {}) is inside an obstacle or within the robot radius {} of one", city, at.x, at.y, radius));
    throw InputError(fmt::format("{} at ({}, {}) is outside the free space", city, at.x, at.y));
  }
}

// Refuses, before building them, distance structures above memory_limit_mb().
void check_memory(const mesh::Environment& env, const std::vector<Point>& points, bool node_queries, double exact_limit) {
  // The distance fields dominate memory (paths::field_bytes: 12 bytes per city x graph node, or
  // about 6 in the Compact layout, 2 in Paths, above exact_limit bytes of Exact fields). Refuse up
  // front instead of failing half-way.
  const int vertices = env.partition().vertex_count(), cities = static_cast<int>(points.size());
  const double nodes = static_cast<double>(vertices) + cities;
  const double need_mb = paths::field_bytes(vertices, cities, node_queries, exact_limit) / (1024.0 * 1024.0);
  const double limit_mb = memory_limit_mb();
  if (need_mb > limit_mb)
    throw InputError(
        fmt::format("problem too large: the distance fields need about {} MB ({} cities x {:.0f} graph nodes x "
                    "{:.0f} bytes), {}",
                    format_megabytes(need_mb), points.size(), nodes, need_mb * 1024.0 * 1024.0 / (cities * nodes),
                    over_memory_limit(limit_mb)));
  // The visibility graph and its cone index grow super-linearly; estimated from a sample.
  const paths::GraphEstimate graph = paths::estimate_graph(env, points);
  if (need_mb + graph.megabytes() > limit_mb)
    throw InputError(
        fmt::format("problem too large: the visibility graph needs about {} MB (~{:.2g} edges, ~{:.2g} view "
                    "cones, extrapolated from {} of {} sources) besides {} MB of distance fields, {}",
                    format_megabytes(graph.megabytes()), graph.edges, graph.cones, graph.sampled, graph.sources,
                    format_megabytes(need_mb), over_memory_limit(limit_mb)));
}

// The free space the robots move in: the depot's component of W at the robot radius.
struct MapPart {
  std::unique_ptr<mesh::Environment> env;      ///< the depot's component
  std::unique_ptr<geometry::Domain> original;  ///< the map before inflation
  int components = 1;                          ///< components of W at the radius
};

MapPart build_map(const ProblemInput& in, const DepotChoice& dc, double radius) {
  FreeSpace w = free_space(in, radius);
  const size_t chosen = depot_component(w.components, in, dc);
  MapPart m;
  m.components = static_cast<int>(w.components.size());
  m.env = std::make_unique<mesh::Environment>(std::move(w.components[chosen]));
  m.original = std::make_unique<geometry::Domain>(std::move(w.map));
  check_cities_reachable(*m.env, w.components, chosen, in, radius);
  return m;
}

// The oracle city list: the depot first (an input city or an added point), then the other
// input cities in input order, and the index maps both ways.
struct OracleCities {
  std::vector<Point> points;
  std::vector<int> input_index;   ///< per oracle city: input city, -1 for an added depot
  std::vector<int> oracle_index;  ///< per input city: oracle city
  Point depot{};
  int depot_input = -1;
};

OracleCities oracle_cities(const ProblemInput& in, const DepotChoice& dc, const mesh::Environment* env) {
  const auto& cities = in.cities;
  OracleCities oc;
  if (dc.rule == DepotRule::InputCity) {
    oc.depot = cities[dc.city];
    oc.depot_input = dc.city;
    oc.input_index.push_back(dc.city);
  } else {
    if (dc.rule == DepotRule::Point)
      oc.depot = dc.point;
    else
      oc.depot = env ? center_depot(*env) : cities_centroid(cities);
    oc.input_index.push_back(-1);
  }
  oc.points.push_back(oc.depot);
  for (size_t i = 0; i < cities.size(); ++i) {
    if (static_cast<int>(i) == oc.depot_input) continue;
    oc.points.push_back(cities[i]);
    oc.input_index.push_back(static_cast<int>(i));
  }
  oc.oracle_index.assign(cities.size(), 0);  // the depot city keeps 0
  for (size_t c = 1; c < oc.input_index.size(); ++c) oc.oracle_index[oc.input_index[c]] = static_cast<int>(c);
  return oc;
}

// The fleet in oracle ids: each distinct start or fixed end that is not the depot becomes a
// terminal, appended after the goals (so the oracle gives its exact distances and paths).
struct FleetIds {
  std::vector<Point> terminals;  ///< local frame, oracle ids first_id, first_id + 1, ...
  std::vector<solvers::RobotSpec> specs;
  std::vector<std::string> names;
};

// Why `p` (local frame, not in the free space the robots move in) is refused, for a message.
std::string outside_reason(const geometry::Domain& original, Point p, double radius) {
  if (original.locate(p) == geometry::PointLocation::Outside) return "is outside the map or inside an obstacle";
  if (radius > 0) return fmt::format("is within the robot radius {} of an obstacle or the border", radius);
  return "is not reachable from the depot (separate free-space component)";
}

// `env` and `original`: the depot's free-space component and the map before inflation (both null
// without a map, where every finite point is a valid terminal).
FleetIds fleet_ids(const Fleet& fleet, const ProblemInput& in, const OracleCities& oc, const mesh::Environment* env,
                   const geometry::Domain* original, double radius) {
  check_fleet(fleet, "");
  FleetIds ids;
  const int first_id = static_cast<int>(oc.points.size());
  // Oracle id of point `given` (input frame): the depot, an earlier terminal or a new one.
  auto id_of = [&](Point given, const std::string& label) {
    const Point p = given - in.origin;
    if (geometry::same_coordinates(p, oc.depot)) return 0;
    for (size_t t = 0; t < ids.terminals.size(); ++t)
      if (geometry::same_coordinates(p, ids.terminals[t])) return first_id + static_cast<int>(t);
    if (env && env->locate(p) < 0)
      throw InputError(fmt::format("{} ({}, {}) {}", label, given.x, given.y, outside_reason(*original, p, radius)));
    ids.terminals.push_back(p);
    return first_id + static_cast<int>(ids.terminals.size()) - 1;
  };
  for (size_t i = 0; i < fleet.robots.size(); ++i) {
    const Robot& r = fleet.robots[i];
    const auto label = [&](const std::string& l, const char* field) {
      return l.empty() ? fmt::format("robots[{}].{}", i, field) : l;
    };
    solvers::RobotSpec spec;
    spec.start = r.start ? id_of(*r.start, label(r.start_label, "start")) : 0;
    spec.end = r.end == EndKind::Open    ? solvers::kOpenEnd
               : r.end == EndKind::Start ? spec.start
                                         : id_of(r.end_point, label(r.end_label, "end"));
    spec.speed = r.speed;
    spec.max_length = r.max_length;
    ids.specs.push_back(spec);
    ids.names.push_back(r.name);
  }
  return ids;
}

std::unique_ptr<paths::Oracle> build_oracle(const mesh::Environment* env, const std::vector<Point>& points,
                                            geometry::Metric metric, const ProblemOptions& opt, int goals) {
  if (!env) return std::make_unique<paths::EuclideanOracle>(points, metric);
  const bool node_queries = !opt.node_queries || opt.node_queries(goals);
  paths::run_stage(opt.progress, paths::PreprocessStage::GraphEstimate,
                   [&] { check_memory(*env, points, node_queries, opt.exact_field_limit); });
  try {
    const paths::FieldLayout layout = paths::field_layout(env->partition().vertex_count(), static_cast<int>(points.size()),
                                                          node_queries, opt.exact_field_limit);
    return std::make_unique<paths::GeodesicOracle>(*env, points, opt.threads, opt.progress, layout);
  } catch (const InputError& e) {
    // Re-word oracle indices (depot first) as input city indices.
    throw InputError(std::string(e.what()) + " (oracle index; 0 = depot)");
  }
}

// Refuses limits no plan can meet (issue 14): every route of a robot with a fixed end is at
// least its start-end distance, and a goal's route is at least start -> goal -> end (start ->
// goal when open) by the triangle inequality of shortest paths; a goal no robot can serve so
// within its max_length makes every plan infeasible. O(goals x robots).
void check_fleet_limits(const Problem& pr) {
  const auto& fleet = pr.fleet();
  for (size_t r = 0; r < fleet.size(); ++r) {
    const double need = solvers::route_length(pr.oracle(), fleet[r], {}) * pr.scale();
    // (over_length_limit: the rule the plans are judged by, so nothing it would pass is refused.)
    if (over_length_limit(need, fleet[r].max_length))
      throw InputError(fmt::format("{}: the shortest route from its start to its end is {}, above its max_length {}",
                                   pr.robot_label(static_cast<int>(r)), format_apart(need, fleet[r].max_length),
                                   format_apart(fleet[r].max_length, need)));
  }
  for (int g = 1; g <= pr.goal_count() && !fleet.empty(); ++g) {
    double best_excess = INFINITY, best_need = 0;
    size_t best = 0;
    bool reachable = false;
    for (size_t r = 0; r < fleet.size(); ++r) {
      const double need = solvers::route_length(pr.oracle(), fleet[r], {g}) * pr.scale();
      reachable = reachable || !over_length_limit(need, fleet[r].max_length);
      if (need - fleet[r].max_length < best_excess) {
        best_excess = need - fleet[r].max_length;
        best_need = need;
        best = r;
      }
    }
    if (reachable) continue;
    const Point at = pr.oracle_points()[g] + pr.origin();
    throw InputError(
        fmt::format("{} at ({}, {}) is out of every robot's reach: the shortest route through it alone is {} for {}, above its "
                    "max_length {}",
                    city_name(pr.input(), static_cast<size_t>(pr.input_index(g))), at.x, at.y,
                    format_apart(best_need, fleet[best].max_length), pr.robot_label(static_cast<int>(best)),
                    format_apart(fleet[best].max_length, best_need)));
  }
}

}  // namespace

std::vector<solvers::RobotSpec> Problem::robot_specs(int k) const {
  if (fleet_.empty()) return solvers::uniform_fleet(k);
  if (k != static_cast<int>(fleet_.size()))
    throw InputError("robots", fmt::format("{} does not match the fleet's {} robots", k, fleet_.size()));
  return fleet_;
}

std::string Problem::robot_name(int r) const {
  return r >= 0 && static_cast<size_t>(r) < robot_names_.size() ? robot_names_[r] : std::string();
}

std::string Problem::robot_label(int r) const {
  const std::string name = robot_name(r);
  return name.empty() ? fmt::format("robot {}", r + 1) : fmt::format("robot {} ({})", r + 1, name);
}

bool Problem::fleet_is_special() const {
  if (fleet_.empty()) return false;
  if (!solvers::is_uniform(fleet_)) return true;
  return std::any_of(robot_names_.begin(), robot_names_.end(), [](const std::string& n) { return !n.empty(); });
}

std::string Problem::name() const {
  if (!input_.name.empty()) return input_.name;
  return std::filesystem::path(input_.source).stem().string();
}

geometry::BoundingBox Problem::extent() const {
  if (env_) return domain_box(env_->domain());
  geometry::BoundingBox b;
  for (const Point& p : points_) b.add(p);
  return b;
}

double Problem::diagonal() const { return env_ ? extent().diagonal() : std::max(extent().diagonal(), 1e-9); }

Problem Problem::from_input(ProblemInput in, const ProblemOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (opt.scale) {
    if (!acceptable_scale(*opt.scale)) throw InputError("--scale " + scale_rule(*opt.scale));
    in.scale = *opt.scale;
  }
  if (!(opt.exact_field_limit >= 0))
    throw InputError("exact_field_limit", fmt::format("must be a number of bytes >= 0, got {}", opt.exact_field_limit));
  const double radius = opt.robot_radius.value_or(in.robot_radius);
  if (!(std::isfinite(radius) && radius >= 0))
    throw InputError(fmt::format("--robot-radius must be a finite number >= 0, got {}", radius));
  // An instance has no obstacles to inflate: the radius would be ignored without a word.
  if (!in.has_map && radius > 0)
    throw InputError(
        fmt::format("robot radius {} applies to maps, whose obstacles the robots keep clear of; {} is an "
                    "instance without obstacles",
                    radius, in.source.empty() ? std::string("the input") : in.source));
  check_cities(in);
  const DepotChoice dc = resolve_depot(in, opt);
  Problem pr;
  pr.scale_ = in.scale;
  if (in.has_map) {
    MapPart m;
    paths::run_stage(opt.progress, paths::PreprocessStage::FreeSpace, [&] { m = build_map(in, dc, radius); });
    pr.env_ = std::move(m.env);
    pr.original_ = std::move(m.original);
    pr.components_ = m.components;
    pr.robot_radius_ = radius;
  }
  OracleCities oc;
  if (pr.env_ && dc.rule == DepotRule::Center)
    paths::run_stage(opt.progress, paths::PreprocessStage::Depot, [&] { oc = oracle_cities(in, dc, pr.env_.get()); });
  else
    oc = oracle_cities(in, dc, pr.env_.get());
  pr.goals_ = static_cast<int>(oc.points.size()) - 1;
  if (opt.fleet) {
    FleetIds ids = fleet_ids(*opt.fleet, in, oc, pr.env_.get(), pr.original_.get(), radius);
    oc.points.insert(oc.points.end(), ids.terminals.begin(), ids.terminals.end());
    oc.input_index.resize(oc.points.size(), -1);
    pr.fleet_ = std::move(ids.specs);
    pr.robot_names_ = std::move(ids.names);
  }
  pr.depot_ = oc.depot;
  pr.depot_input_ = oc.depot_input;
  pr.points_ = std::move(oc.points);
  pr.input_index_ = std::move(oc.input_index);
  pr.oracle_index_ = std::move(oc.oracle_index);
  pr.oracle_ = build_oracle(pr.env_.get(), pr.points_, in.metric, opt, pr.goals_);
  pr.input_ = std::move(in);
  check_fleet_limits(pr);
  pr.prep_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return pr;
}

namespace {

// An in-memory input: its fields name the messages (empty source), the local frame as a file's.
ProblemInput memory_input(bool has_map, geometry::Ring border, std::vector<geometry::Ring> holes, std::vector<Point> cities) {
  ProblemInput in;
  in.has_map = has_map;
  in.border = std::move(border);
  in.holes = std::move(holes);
  in.cities = std::move(cities);
  in.origin = geometry::to_local_frame(in.border, in.holes, in.cities);
  return in;
}

}  // namespace

Problem Problem::from_polygon(const std::vector<Point>& border, const std::vector<std::vector<Point>>& holes,
                              const std::vector<Point>& cities, const ProblemOptions& opt) {
  return from_input(memory_input(true, border, holes, cities), opt);
}

Problem Problem::from_points(const std::vector<Point>& cities, const ProblemOptions& opt) {
  return from_input(memory_input(false, {}, {}, cities), opt);
}

void check_fleet_fits(const Problem& pr) {
  if (pr.has_fleet() && static_cast<int>(pr.fleet().size()) > pr.goal_count())
    throw InputError(fmt::format("the fleet has {} robots, more than the {} goals", pr.fleet().size(), pr.goal_count()));
}

}  // namespace polymtsp::problem
