#include "polymtsp/sensing/sensor_placement.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <queue>
#include <random>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/geometry/predicates.hpp"
#include "polymtsp/paths/visibility.hpp"

namespace polymtsp::sensing {

namespace {

// Uniform grid of points of W with spacing h, offset by `phase` (fraction of h).
std::vector<Point> grid_points(const mesh::Environment& env, double h, double phase) {
  const auto& d = env.domain();
  std::vector<Point> out;
  const long nx = static_cast<long>(std::floor((d.max_x() - d.min_x()) / h)) + 1;
  const long ny = static_cast<long>(std::floor((d.max_y() - d.min_y()) / h)) + 1;
  if (static_cast<double>(nx) * static_cast<double>(ny) > 5e7)
    throw InputError(
        fmt::format("sensing range is too small for this map: the coverage sample would hold {:.3g} points (limit 5e7)",
                    static_cast<double>(nx) * static_cast<double>(ny)));
  for (long j = 0; j < ny; ++j)
    for (long i = 0; i < nx; ++i) {
      const Point p{d.min_x() + (i + phase) * h, d.min_y() + (j + phase) * h};
      if (env.locate(p) >= 0) out.push_back(p);
    }
  return out;
}

// Points along every ring edge at spacing <= h (the boundary is where shadows start).
std::vector<Point> boundary_points(const mesh::Environment& env, double h) {
  std::vector<Point> out;
  auto ring = [&](const geometry::Ring& r) {
    for (size_t i = 0; i < r.size(); ++i) {
      const Point a = r[i], b = r[(i + 1) % r.size()];
      const int steps = std::max(1, static_cast<int>(std::ceil(geometry::distance(a, b) / h)));
      for (int s = 0; s < steps; ++s) {
        // Rounding may put an interpolated point a hair outside W; such points are dropped
        // (their neighbours on the same edge and the grid still sample that boundary).
        const Point q = geometry::lerp(a, b, static_cast<double>(s) / steps);
        if (env.locate(q) >= 0) out.push_back(q);
      }
    }
  };
  ring(env.domain().border());
  for (const auto& hole : env.domain().holes()) ring(hole);
  return out;
}

// Points inside every cell of the partition: its centroid and points pulled from each corner
// and edge midpoint towards it. Thin pockets smaller than the grid spacing are cells of their
// own, so every part of W gets sampled whatever its size.
std::vector<Point> cell_points(const mesh::Environment& env) {
  const auto& P = env.partition();
  std::vector<Point> out;
  for (int c = 0; c < P.cell_count(); ++c) {
    const auto pts = P.cell_points(c);
    const int n = static_cast<int>(pts.size());
    Point g{0, 0};
    for (const Point& p : pts) g = g + p;
    g = (1.0 / n) * g;  // vertex average: inside the convex cell
    out.push_back(g);
    for (int i = 0; i < n; ++i) {
      out.push_back(geometry::lerp(pts[i], g, 0.15));
      out.push_back(geometry::lerp(geometry::lerp(pts[i], pts[(i + 1) % n], 0.5), g, 0.15));
    }
  }
  std::vector<Point> kept;
  for (const Point& p : out)
    if (env.locate(p) >= 0) kept.push_back(p);
  return kept;
}

// Points just inside W next to each reflex vertex, on the bisector of the free angle: from
// there a sensor looks around the corner.
std::vector<Point> corner_points(const mesh::Environment& env, double eps) {
  const auto& P = env.partition();
  std::vector<Point> out;
  for (int v = 0; v < P.vertex_count(); ++v) {
    if (!P.is_reflex(v)) continue;
    const Point p = P.point(v), a = P.point(P.prev_on_ring(v)), b = P.point(P.next_on_ring(v));
    Point u1 = a - p, u2 = b - p;
    u1 = (1.0 / geometry::norm(u1)) * u1;
    u2 = (1.0 / geometry::norm(u2)) * u2;
    Point bis = u1 + u2;  // points into the obstacle for a reflex vertex: go the other way
    const double nb = geometry::norm(bis);
    bis = nb > 1e-12 ? (-1.0 / nb) * bis : Point{-u1.y, u1.x};
    const Point q = p + eps * bis;
    if (env.locate(q) >= 0) out.push_back(q);
  }
  return out;
}

}  // namespace

int component_of(const Components& w, Point p) {
  for (size_t c = 0; c < w.size(); ++c) {
    const auto& d = w[c]->domain();
    if (p.x < d.min_x() || p.x > d.max_x() || p.y < d.min_y() || p.y > d.max_y()) continue;
    if (w[c]->locate(p) >= 0) return static_cast<int>(c);
  }
  return -1;
}

void make_representable(const Components& w, std::vector<Point>& locations, Point origin) {
  if (origin.x == 0 && origin.y == 0) return;
  // Grid point i steps from v in the file's coordinates, brought back to the local frame (exact:
  // the origin is within a factor 2 of every file coordinate, io::to_local_frame).
  auto step = [](double v, double o, int i) {
    double f = v + o;
    for (; i > 0; --i) f = std::nextafter(f, INFINITY);
    for (; i < 0; ++i) f = std::nextafter(f, -INFINITY);
    return f - o;
  };
  for (Point& p : locations) {
    const int comp = component_of(w, p);
    const Point r{step(p.x, origin.x, 0), step(p.y, origin.y, 0)};
    if (comp < 0 || component_of(w, r) == comp) {
      p = r;
      continue;
    }
    std::optional<Point> best;
    for (int i = -2; i <= 2; ++i)
      for (int j = -2; j <= 2; ++j) {
        const Point q{step(p.x, origin.x, i), step(p.y, origin.y, j)};
        if ((!best || geometry::distance(p, q) < geometry::distance(p, *best)) && component_of(w, q) == comp) best = q;
      }
    p = best.value_or(r);
  }
}

Point interior_point(const mesh::Environment& env) {
  const auto& P = env.partition();
  int best = 0;
  for (int c = 1; c < P.cell_count(); ++c)
    if (P.cell_area(c) > P.cell_area(best)) best = c;
  const auto pts = P.cell_points(best);
  Point g{0, 0};
  for (const Point& p : pts) g = g + p;
  return (1.0 / static_cast<double>(pts.size())) * g;
}

std::vector<PlacementResult> place_sensors(const Components& w, const PlacementParams& prm) {
  std::vector<PlacementResult> out;
  out.reserve(w.size());
  for (const mesh::Environment* e : w) out.push_back(place_sensors(*e, prm));
  return out;
}

namespace {

// Refuses parameters outside their documented limits (sensor_placement.hpp).
void check_placement_params(const PlacementParams& prm) {
  if (!(std::isfinite(prm.range) && prm.range > 0))
    throw InputError(fmt::format("--range must be a positive number, got {}", prm.range));
  if (!(prm.target_spacing > 0 && prm.target_spacing <= 0.5)) throw InputError("target_spacing must be in (0, 0.5]");
  if (!(prm.candidate_spacing > 0 && prm.candidate_spacing <= 1)) throw InputError("candidate_spacing must be in (0, 1]");
  if (prm.random_candidates < 0) throw InputError("random_candidates must be >= 0");
}

// The coverage sample: a grid of spacing h, the boundary (where shadows start) and points in
// every cell (pockets smaller than the grid).
std::vector<Point> coverage_targets(const mesh::Environment& env, double h) {
  std::vector<Point> targets = grid_points(env, h, 0.5);
  for (const Point& p : boundary_points(env, h)) targets.push_back(p);
  for (const Point& p : cell_points(env)) targets.push_back(p);
  return targets;
}

// Candidate locations: a grid, points just around reflex corners (they look around them), points
// in every cell, and uniformly random points of W (seeded) so that no grid artefact decides alone.
std::vector<Point> candidate_locations(const mesh::Environment& env, const PlacementParams& prm) {
  const double D = prm.range;
  std::vector<Point> cand = grid_points(env, prm.candidate_spacing * D, 0.25);
  for (const Point& p : corner_points(env, 0.05 * D)) cand.push_back(p);
  for (const Point& p : cell_points(env)) cand.push_back(p);
  std::mt19937_64 rng(prm.seed);
  const auto& d = env.domain();
  std::uniform_real_distribution<double> ux(d.min_x(), d.max_x()), uy(d.min_y(), d.max_y());
  int added = 0;
  for (long tries = 0; added < prm.random_candidates && tries < 100L * prm.random_candidates + 1000; ++tries) {
    const Point p{ux(rng), uy(rng)};
    if (env.locate(p) >= 0) {
      cand.push_back(p);
      ++added;
    }
  }
  return cand;
}

// Which of `points` a location sees within `range`: a range-limited cone expansion from the
// location (paths::VisibilityExpander), so a covering set costs the cells within range only.
class RangeVisibility {
 public:
  RangeVisibility(const mesh::Environment& env, const std::vector<Point>& points, double range)
      : env_(env), points_(points), range_(range), cells_(env, points), ex_(env, points, cells_) {
    ex_.set_range(range);
  }

  /// Ids of the points visible from p within range, ascending; empty when p is outside W.
  std::vector<int> seen_from(Point p) const {
    std::vector<int> out;
    const int cell = env_.locate(p);
    if (cell < 0) return out;
    ex_.from_point(
        p, cell, -1, [](int) {},
        [&](int t) {
          if (geometry::distance(p, points_[t]) <= range_) out.push_back(t);
        });
    std::sort(out.begin(), out.end());
    return out;
  }

 private:
  const mesh::Environment& env_;
  const std::vector<Point>& points_;
  double range_;
  paths::CityCells cells_;
  paths::VisibilityExpander ex_;
};

// The set-cover state the steps below share: candidate locations, the targets each one covers
// (ascending ids), the chosen candidates and, per target, how many chosen candidates cover it.
struct Cover {
  std::vector<Point> cand;
  std::vector<std::vector<int>> covers;
  std::vector<int> sol;
  std::vector<int> count;
};

// Lazy greedy set cover: the candidate covering most uncovered targets first (ties: lower index).
// Returns the chosen candidates in order of choice; `covered` marks the targets they cover.
std::vector<int> greedy_cover(const Cover& cv, int T, std::vector<char>& covered) {
  covered.assign(T, 0);
  std::vector<int> chosen;
  using Item = std::pair<int, int>;  // (gain, -index)
  std::priority_queue<Item> pq;
  for (int c = 0; c < static_cast<int>(cv.cand.size()); ++c)
    if (!cv.covers[c].empty()) pq.emplace(static_cast<int>(cv.covers[c].size()), -c);
  int left = T;
  while (left > 0 && !pq.empty()) {
    auto [g, negc] = pq.top();
    pq.pop();
    const int c = -negc;
    int gain = 0;
    for (int t : cv.covers[c]) gain += !covered[t];
    if (gain == 0) continue;
    if (gain < g) {  // stale gain: requeue with the current one
      pq.emplace(gain, negc);
      continue;
    }
    chosen.push_back(c);
    for (int t : cv.covers[c])
      if (!covered[t]) {
        covered[t] = 1;
        --left;
      }
  }
  return chosen;
}

// Targets no candidate covers (narrow pockets) get a location at the target itself, appended to
// the candidates and to `chosen`.
void cover_pockets(const std::vector<Point>& targets, const RangeVisibility& vis, std::vector<char>& covered, Cover& cv,
                   std::vector<int>& chosen) {
  for (int t = 0; t < static_cast<int>(targets.size()); ++t) {
    if (covered[t]) continue;
    cv.cand.push_back(targets[t]);
    cv.covers.push_back(vis.seen_from(targets[t]));
    if (cv.covers.back().empty()) cv.covers.back().push_back(t);
    chosen.push_back(static_cast<int>(cv.cand.size()) - 1);
    for (int u : cv.covers.back()) covered[u] = 1;
  }
}

// Redundancy elimination: drops chosen locations whose every target another chosen one covers,
// latest (least useful) choices first. Fills cv.sol and cv.count; returns how many were dropped.
int remove_redundant(const std::vector<int>& chosen, int T, Cover& cv) {
  cv.count.assign(T, 0);
  for (int c : chosen)
    for (int t : cv.covers[c]) ++cv.count[t];
  std::vector<char> keep(chosen.size(), 1);
  int removed = 0;
  for (int i = static_cast<int>(chosen.size()) - 1; i >= 0; --i) {
    const auto& cov = cv.covers[chosen[i]];
    if (std::all_of(cov.begin(), cov.end(), [&](int t) { return cv.count[t] >= 2; })) {
      for (int t : cov) --cv.count[t];
      keep[i] = 0;
      ++removed;
    }
  }
  cv.sol.clear();
  for (size_t i = 0; i < chosen.size(); ++i)
    if (keep[i]) cv.sol.push_back(chosen[i]);
  return removed;
}

// Local search on a set cover: 2-for-1 replacements (each removes a location) alternated with
// 1-for-1 shifts that open new ones. Keeps every target covered.
class CoverLocalSearch {
 public:
  CoverLocalSearch(Cover& cv, int T, double range) : cv_(cv), range_(range), by_target_(T) {
    for (int c = 0; c < static_cast<int>(cv_.cand.size()); ++c)
      for (int t : cv_.covers[c]) by_target_[t].push_back(c);
  }

  /// Up to six rounds of 2-for-1 passes then shifts; stops when a round replaces nothing (after
  /// the first) or no shift applies. Returns the number of 2-for-1 replacements.
  int run() {
    for (int round = 0; round < 6; ++round) {
      const int before = swaps_;
      two_for_one();
      if (round > 0 && swaps_ == before) break;
      if (shift() == 0) break;
    }
    return swaps_;
  }

 private:
  // Whether candidate c covers every target in `need` (sorted covers: binary search).
  bool covers_all(int c, const std::vector<int>& need) const {
    const auto& cv = cv_.covers[c];
    return std::all_of(need.begin(), need.end(), [&](int t) { return std::binary_search(cv.begin(), cv.end(), t); });
  }
  // The target of `need` with the fewest covering candidates: the fewest candidates to try.
  int rarest(const std::vector<int>& need) const {
    return *std::min_element(need.begin(), need.end(), [&](int x, int y) { return by_target_[x].size() < by_target_[y].size(); });
  }

  // If one candidate covers every target that only locations a and b cover, replace both by it.
  // Passes until one makes no replacement.
  void two_for_one() {
    auto& sol = cv_.sol;
    auto& count = cv_.count;
    const auto& covers = cv_.covers;
    for (bool improved = true; improved;) {
      improved = false;
      for (size_t ia = 0; ia < sol.size(); ++ia)
        for (size_t ib = ia + 1; ib < sol.size(); ++ib) {
          const int a = sol[ia], b = sol[ib];
          if (geometry::distance(cv_.cand[a], cv_.cand[b]) > 2 * range_) continue;
          // Targets whose every cover in the solution is a or b.
          std::vector<int> need;
          for (int t : covers[a]) {
            const bool in_b = std::binary_search(covers[b].begin(), covers[b].end(), t);
            if (count[t] == 1 || (count[t] == 2 && in_b)) need.push_back(t);
          }
          for (int t : covers[b])
            if (count[t] == 1) need.push_back(t);
          if (need.empty()) continue;
          for (int c : by_target_[rarest(need)]) {
            if (c == a || c == b || !covers_all(c, need)) continue;
            for (int t : covers[a]) --count[t];
            for (int t : covers[b]) --count[t];
            for (int t : covers[c]) ++count[t];
            sol[ia] = c;
            sol.erase(sol.begin() + static_cast<long>(ib));
            --ib;  // the next location moved into slot ib
            ++swaps_;
            improved = true;
            break;
          }
        }
    }
  }

  // 1-for-1 shifts: moves each location to the candidate that still covers everything only it
  // covers but sees the most targets; the extra overlap opens new 2-for-1 replacements. Returns
  // the number of locations moved.
  int shift() {
    auto& sol = cv_.sol;
    auto& count = cv_.count;
    const auto& covers = cv_.covers;
    int moved = 0;
    for (size_t ia = 0; ia < sol.size(); ++ia) {
      const int a = sol[ia];
      std::vector<int> need;
      for (int t : covers[a])
        if (count[t] == 1) need.push_back(t);
      if (need.empty()) continue;
      int best = a;
      for (int c : by_target_[rarest(need)]) {
        if (covers[c].size() <= covers[best].size()) continue;
        if (covers_all(c, need)) best = c;
      }
      if (best == a) continue;
      for (int t : covers[a]) --count[t];
      for (int t : covers[best]) ++count[t];
      sol[ia] = best;
      ++moved;
    }
    return moved;
  }

  Cover& cv_;
  double range_;
  std::vector<std::vector<int>> by_target_;  // inverted index: candidates covering each target
  int swaps_ = 0;
};

// One refinement round: covers the uncovered samples U greedily by the candidates that see them
// (seen_by: those candidates per sample, within the planning range); a sample no candidate sees gets a
// location at itself, one per round (the next round's sample decides whether more are needed).
// Returns the number of locations added.
int cover_samples(const std::vector<Point>& U, const std::vector<std::vector<int>>& seen_by, Cover& cv) {
  int added = 0;
  std::vector<char> done_u(U.size(), 0);
  for (;;) {
    std::map<int, int> gain;
    for (size_t u = 0; u < U.size(); ++u)
      if (!done_u[u])
        for (int c : seen_by[u]) ++gain[c];
    if (gain.empty()) break;
    int best = -1, bg = 0;
    for (const auto& [c, g] : gain)
      if (g > bg) {
        bg = g;
        best = c;
      }
    cv.sol.push_back(best);
    ++added;
    for (size_t u = 0; u < U.size(); ++u)
      if (!done_u[u] && std::find(seen_by[u].begin(), seen_by[u].end(), best) != seen_by[u].end()) done_u[u] = 1;
  }
  for (size_t u = 0; u < U.size(); ++u)
    if (!done_u[u]) {
      cv.cand.push_back(U[u]);
      cv.covers.emplace_back();
      cv.sol.push_back(static_cast<int>(cv.cand.size()) - 1);
      ++added;
      break;
    }
  return added;
}

// Adaptive refinement: a cell may be partly shadowed from every location covering its sample
// points. Samples W (internal seed, independent of the checker's default) and covers what is
// uncovered (cover_samples); at most three rounds. Returns the number of locations added.
int refine(const mesh::Environment& env, const PlacementParams& prm, double plan_range, Cover& cv) {
  // Built on the candidates as they are now: a location added at a sample is not a candidate.
  const RangeVisibility from_candidates(env, cv.cand, plan_range);
  int refined = 0;
  for (int round = 0; round < 3; ++round) {
    std::vector<Point> locs;
    for (int c : cv.sol) locs.push_back(cv.cand[c]);
    const auto rep = check_coverage(env, locs, prm.range, 20000, prm.seed * 7919 + 101 + static_cast<uint64_t>(round));
    if (rep.uncovered_points.empty()) break;
    const auto& U = rep.uncovered_points;
    std::vector<std::vector<int>> seen_by(U.size());  // candidates seeing each uncovered sample
    for (size_t u = 0; u < U.size(); ++u) seen_by[u] = from_candidates.seen_from(U[u]);
    refined += cover_samples(U, seen_by, cv);
  }
  return refined;
}

}  // namespace

PlacementResult place_sensors(const mesh::Environment& env, const PlacementParams& prm) {
  check_placement_params(prm);
  const double D = prm.range;
  const double h = prm.target_spacing * D;
  // Planning with range D - h/sqrt(2) keeps every point within h/sqrt(2) of a grid target (so of
  // a covered target) inside the true range of its location: the sample's gaps cost no range.
  const std::vector<Point> targets = coverage_targets(env, h);
  const double Dplan = D - h / std::sqrt(2.0);
  const int T = static_cast<int>(targets.size());
  Cover cv;
  cv.cand = candidate_locations(env, prm);
  const RangeVisibility targets_seen(env, targets, Dplan);  // the targets a point sees
  cv.covers.reserve(cv.cand.size());
  for (const Point& p : cv.cand) cv.covers.push_back(targets_seen.seen_from(p));
  std::vector<char> covered;
  std::vector<int> chosen = greedy_cover(cv, T, covered);
  cover_pockets(targets, targets_seen, covered, cv, chosen);
  PlacementResult res;
  res.removed_redundant = remove_redundant(chosen, T, cv);
  res.swaps = CoverLocalSearch(cv, T, Dplan).run();
  res.refinement_added = refine(env, prm, Dplan, cv);
  for (int c : cv.sol) res.locations.push_back(cv.cand[c]);
  // A component so small that no sample point fell inside it still gets its location.
  if (res.locations.empty()) res.locations.push_back(interior_point(env));
  res.targets = T;
  res.candidates = static_cast<int>(cv.cand.size());
  return res;
}

CoverageReport check_coverage(const Components& w, const std::vector<Point>& locs, double range, int samples, uint64_t seed) {
  if (!(std::isfinite(range) && range > 0)) throw InputError(fmt::format("--range must be a positive number, got {}", range));
  if (samples < 1 || samples > kMaxCheckSamples)
    throw InputError(fmt::format("--samples must be in [1, {}], got {}", kMaxCheckSamples, samples));
  if (w.empty()) throw InputError("the free space has no component to check");
  // Bounding box of W: the union of the components' boxes.
  double x0 = w[0]->domain().min_x(), y0 = w[0]->domain().min_y(), x1 = w[0]->domain().max_x(), y1 = w[0]->domain().max_y();
  for (const mesh::Environment* e : w) {
    x0 = std::min(x0, e->domain().min_x());
    y0 = std::min(y0, e->domain().min_y());
    x1 = std::max(x1, e->domain().max_x());
    y1 = std::max(y1, e->domain().max_y());
  }
  CoverageReport rep;
  rep.components.resize(w.size());
  std::vector<int> loc_comp(locs.size());
  for (size_t k = 0; k < locs.size(); ++k) {
    loc_comp[k] = component_of(w, locs[k]);
    if (loc_comp[k] < 0)
      throw InputError(fmt::format("location {} at ({}, {}) is outside the free space", k, locs[k].x, locs[k].y));
    ++rep.components[loc_comp[k]].locations;
  }
  // Bucket grid of locations with cell size = range.
  const int nx = std::max(1, std::min(4096, static_cast<int>(std::ceil((x1 - x0) / range))));
  const int ny = std::max(1, std::min(4096, static_cast<int>(std::ceil((y1 - y0) / range))));
  const double cw = (x1 - x0) / nx + 1e-300, ch = (y1 - y0) / ny + 1e-300;
  std::vector<std::vector<int>> grid(static_cast<size_t>(nx) * ny);
  auto bucket = [&](Point p, int& i, int& j) {
    i = std::clamp(static_cast<int>((p.x - x0) / cw), 0, nx - 1);
    j = std::clamp(static_cast<int>((p.y - y0) / ch), 0, ny - 1);
  };
  for (size_t k = 0; k < locs.size(); ++k) {
    int i, j;
    bucket(locs[k], i, j);
    grid[static_cast<size_t>(j) * nx + i].push_back(static_cast<int>(k));
  }
  // Tests one point p of component c (cell pc of it) and records the outcome.
  auto test = [&](Point p, int c, int pc) {
    ++rep.samples;
    ++rep.components[c].samples;
    int i, j;
    bucket(p, i, j);
    bool seen = false;
    for (int jj = std::max(0, j - 1); jj <= std::min(ny - 1, j + 1) && !seen; ++jj)
      for (int ii = std::max(0, i - 1); ii <= std::min(nx - 1, i + 1) && !seen; ++ii)
        for (int k : grid[static_cast<size_t>(jj) * nx + ii]) {
          // Only locations of p's own component can see it: the others are cut off by obstacles.
          if (loc_comp[k] != c || geometry::distance(p, locs[k]) > range) continue;
          if (w[c]->walker().from_point(p, pc, locs[k]) == mesh::Visibility::Visible) {
            seen = true;
            break;
          }
        }
    if (!seen) {
      ++rep.uncovered;
      ++rep.components[c].uncovered;
      if (rep.uncovered_points.size() < 1000) rep.uncovered_points.push_back(p);
    }
  };
  std::mt19937_64 rng(seed ^ 0x9e3779b97f4a7c15ULL);
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1);
  while (rep.samples < samples) {
    const Point p{ux(rng), uy(rng)};
    const int c = component_of(w, p);
    if (c < 0) continue;
    test(p, c, w[c]->locate(p));
  }
  for (size_t c = 0; c < w.size(); ++c)
    if (rep.components[c].samples == 0) {
      const Point p = interior_point(*w[c]);
      test(p, static_cast<int>(c), w[c]->locate(p));
    }
  return rep;
}

CoverageReport check_coverage(const mesh::Environment& env, const std::vector<Point>& locs, double range, int samples,
                              uint64_t seed) {
  return check_coverage(Components{&env}, locs, range, samples, seed);
}

namespace {

// Sutherland-Hodgman step: the part of convex polygon `poly` where cross(d, x - u) * side >= 0,
// i.e. left of the ray u + t d for side = +1, right of it for side = -1.
std::vector<Point> clip_half_plane(const std::vector<Point>& poly, Point u, Point d, double side) {
  std::vector<Point> out;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) {
    const Point a = poly[i], b = poly[(i + 1) % n];
    const double fa = side * geometry::cross(d, a - u), fb = side * geometry::cross(d, b - u);
    if (fa >= 0) out.push_back(a);
    if ((fa >= 0) != (fb >= 0)) out.push_back(a + (fa / (fa - fb)) * (b - a));
  }
  return out;
}

// The piece of the cone's cell seen through the cone (paths::ConeRecord): left of the ray from u
// through R, right of the ray through L.
std::vector<Point> cone_piece(const mesh::ConvexPartition& P, Point u, const paths::ConeRecord& c) {
  const auto cell = P.cell_points(c.cell);
  std::vector<Point> poly(cell.begin(), cell.end());
  if (c.full()) return poly;
  poly = clip_half_plane(poly, u, P.point(c.R) - u, 1.0);
  return clip_half_plane(poly, u, P.point(c.L) - u, -1.0);
}

std::vector<std::vector<Point>> region_with(const mesh::Environment& env, const paths::VisibilityExpander& ex, Point p) {
  std::vector<std::vector<Point>> pieces;
  const int cell = env.locate(p);
  if (cell < 0) return pieces;
  std::vector<paths::ConeRecord> cones;
  ex.record_cones(&cones);
  ex.from_point(
      p, cell, -1, [](int) {}, [](int) {});
  ex.record_cones(nullptr);
  for (const auto& c : cones) {
    auto piece = cone_piece(env.partition(), p, c);
    if (piece.size() >= 3) pieces.push_back(std::move(piece));
  }
  return pieces;
}

}  // namespace

std::vector<std::vector<Point>> visible_region(const mesh::Environment& env, Point p, double range) {
  const std::vector<Point> none;
  const paths::CityCells cells(env, none);
  const paths::VisibilityExpander ex(env, none, cells);
  ex.set_range(range);
  return region_with(env, ex, p);
}

std::vector<std::vector<std::vector<Point>>> visible_regions(const Components& w, const std::vector<Point>& locations,
                                                             double range) {
  std::vector<std::vector<std::vector<Point>>> out(locations.size());
  std::vector<int> comp(locations.size());
  for (size_t i = 0; i < locations.size(); ++i) comp[i] = component_of(w, locations[i]);
  const std::vector<Point> none;
  for (size_t c = 0; c < w.size(); ++c) {
    const paths::CityCells cells(*w[c], none);
    const paths::VisibilityExpander ex(*w[c], none, cells);
    ex.set_range(range);
    for (size_t i = 0; i < locations.size(); ++i)
      if (comp[i] == static_cast<int>(c)) out[i] = region_with(*w[c], ex, locations[i]);
  }
  return out;
}

}  // namespace polymtsp::sensing
