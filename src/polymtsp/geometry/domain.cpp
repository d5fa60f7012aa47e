#include "polymtsp/geometry/domain.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "polymtsp/geometry/clearance.hpp"
#include "polymtsp/geometry/error.hpp"
#include "polymtsp/geometry/predicates.hpp"

namespace polymtsp::geometry {

std::string ring_name(int ring) { return ring == 0 ? std::string("border") : fmt::format("obstacle {}", ring); }

double signed_area(const Ring& ring) {
  double a = 0.0;
  const size_t n = ring.size();
  for (size_t i = 0; i < n; ++i) a += cross(ring[i], ring[(i + 1) % n]);
  return 0.5 * a;
}

namespace {

// Removes consecutive duplicates (also across the wrap) and vertices that lie strictly inside a
// straight run (prev, v, next collinear with v between them). Spikes (v not between) are kept so
// that validation reports them as self-intersections rather than silently changing the shape.
Ring clean_ring(const Ring& in, CleanupReport& rep) {
  Ring r;
  r.reserve(in.size());
  for (const Point& p : in) {
    if (!r.empty() && same_coordinates(r.back(), p)) {
      ++rep.duplicate_vertices;
      continue;
    }
    r.push_back(p);
  }
  while (r.size() > 1 && same_coordinates(r.front(), r.back())) {
    r.pop_back();
    ++rep.duplicate_vertices;
  }
  bool changed = true;
  while (changed && r.size() >= 3) {
    changed = false;
    for (size_t i = 0; i < r.size() && r.size() >= 3; ++i) {
      const Point a = r[(i + r.size() - 1) % r.size()], b = r[i], c = r[(i + 1) % r.size()];
      if (orientation(a, b, c) == Orientation::Collinear && dot(b - a, c - b) > 0.0) {
        r.erase(r.begin() + static_cast<long>(i));
        ++rep.collinear_vertices;
        changed = true;
        --i;
      }
    }
  }
  return r;
}

struct Box {
  double x0, y0, x1, y1;
  bool overlaps(const Box& o) const { return x0 <= o.x1 && o.x0 <= x1 && y0 <= o.y1 && o.y0 <= y1; }
};

Box ring_box(const Ring& r) {
  Box b{r[0].x, r[0].y, r[0].x, r[0].y};
  for (const Point& p : r) {
    b.x0 = std::min(b.x0, p.x);
    b.y0 = std::min(b.y0, p.y);
    b.x1 = std::max(b.x1, p.x);
    b.y1 = std::max(b.y1, p.y);
  }
  return b;
}

// Rings passing through p (for naming the place of a GEOS validity failure). GEOS computes an
// intersection point, which may be off the rings by rounding: rings within 1e-9 of the map size
// count; if none is that close, the nearest ring is named.
std::vector<int> rings_through(const std::vector<const Ring*>& rings, Point p) {
  std::vector<double> dist(rings.size(), INFINITY);
  double size = 0;
  for (size_t k = 0; k < rings.size(); ++k) {
    const Ring& r = *rings[k];
    for (size_t i = 0; i < r.size(); ++i) {
      dist[k] = std::min(dist[k], point_segment_distance(p, r[i], r[(i + 1) % r.size()]));
      size = std::max({size, std::abs(r[i].x), std::abs(r[i].y)});
    }
  }
  std::vector<int> out;
  for (size_t k = 0; k < rings.size(); ++k)
    if (dist[k] <= 1e-9 * std::max(size, 1.0)) out.push_back(static_cast<int>(k));
  if (out.empty()) out.push_back(static_cast<int>(std::min_element(dist.begin(), dist.end()) - dist.begin()));
  return out;
}

}  // namespace

Domain::Domain(Ring border, std::vector<Ring> holes, double scale) : scale_(scale) {
  if (!(std::isfinite(scale) && scale > 0.0))
    throw InputError(fmt::format("scale must be a positive finite number, got {}", scale));
  std::vector<Ring> rings;
  rings.reserve(holes.size() + 1);
  rings.push_back(std::move(border));
  for (auto& h : holes) rings.push_back(std::move(h));
  for (size_t k = 0; k < rings.size(); ++k) {
    for (size_t i = 0; i < rings[k].size(); ++i) {
      const Point& p = rings[k][i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y))
        throw InputError(
            fmt::format("{} vertex {} has a non-finite coordinate ({}, {})", ring_name(static_cast<int>(k)), i, p.x, p.y));
      if (!acceptable_coordinates(p))
        throw InputError(
            fmt::format("{} vertex {} has a coordinate beyond +-1e15 ({}, {})", ring_name(static_cast<int>(k)), i, p.x, p.y));
    }
    const size_t before = rings[k].size();
    CleanupReport local;
    Ring cleaned = clean_ring(rings[k], local);
    Ring sorted = rings[k];
    std::sort(sorted.begin(), sorted.end(), [](Point a, Point b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    const size_t distinct = static_cast<size_t>(
        std::unique(sorted.begin(), sorted.end(), [](Point a, Point b) { return same_coordinates(a, b); }) - sorted.begin());
    if (distinct < 3)
      throw InputError(fmt::format("{} has fewer than 3 distinct vertices ({} given)", ring_name(static_cast<int>(k)), before));
    if (cleaned.size() < 3)
      throw InputError(fmt::format("{} has zero area (all {} vertices collinear)", ring_name(static_cast<int>(k)), distinct));
    const double a = signed_area(cleaned);
    if (a == 0.0) {
      // Zero signed area with >= 3 non-collinear vertices: a figure-eight or a degenerate spike.
      GeosGeom lr = ring_to_geos_line(cleaned);
      if (GEOSisSimple_r(geos_context(), lr.get()) == 0)
        throw InputError(fmt::format("invalid map: {} intersects itself", ring_name(static_cast<int>(k))));
      throw InputError(fmt::format("{} has zero area", ring_name(static_cast<int>(k))));
    }
    cleanup_.duplicate_vertices += local.duplicate_vertices;
    cleanup_.collinear_vertices += local.collinear_vertices;
    rings[k] = std::move(cleaned);
    // Border counter-clockwise, holes clockwise: free space on the left of every directed edge.
    if ((k == 0) != (a > 0.0)) std::reverse(rings[k].begin(), rings[k].end());
  }
  border_ = std::move(rings[0]);
  holes_.assign(std::make_move_iterator(rings.begin() + 1), std::make_move_iterator(rings.end()));

  GEOSContextHandle_t h = geos_context();
  GeosGeom poly = to_geos();
  char* reason = nullptr;
  GEOSGeometry* location = nullptr;
  const char valid = GEOSisValidDetail_r(h, poly.get(), 0, &reason, &location);
  if (valid != 1) {
    std::string why = reason ? reason : "unknown reason";
    double lx = NAN, ly = NAN;
    if (location) {
      GEOSGeomGetX_r(h, location, &lx);
      GEOSGeomGetY_r(h, location, &ly);
      GEOSGeom_destroy_r(h, location);
    }
    if (reason) GEOSFree_r(h, reason);
    std::vector<const Ring*> all{&border_};
    for (const Ring& hr : holes_) all.push_back(&hr);
    std::string lower = why;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    // Name every ring passing through the reported location (two rings for a crossing).
    std::string where;
    if (std::isfinite(lx)) {
      const std::vector<int> near = rings_through(all, {lx, ly});
      for (size_t i = 0; i < near.size(); ++i) where += (i ? " and " : "") + ring_name(near[i]);
    }
    if (where.empty()) where = "border";
    throw InputError(fmt::format("invalid map: {} at ({}, {}) on {}", lower, lx, ly, where));
  }
  // GEOS accepts rings that touch in single points; our partition and visibility code needs
  // separated rings, so touching holes (or a hole touching the border) are an error too.
  std::vector<Box> boxes;
  std::vector<const Ring*> all{&border_};
  for (const Ring& hr : holes_) all.push_back(&hr);
  for (const Ring* r : all) boxes.push_back(ring_box(*r));
  std::vector<int> order(all.size());
  for (size_t i = 0; i < all.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return boxes[a].x0 < boxes[b].x0; });
  for (size_t ii = 0; ii < order.size(); ++ii) {
    const int i = order[ii];
    for (size_t jj = ii + 1; jj < order.size(); ++jj) {
      const int j = order[jj];
      if (boxes[j].x0 > boxes[i].x1 && i != 0) break;
      if (!boxes[i].overlaps(boxes[j])) continue;
      GeosGeom li = ring_to_geos_line(*all[i]);
      GeosGeom lj = ring_to_geos_line(*all[j]);
      if (GEOSIntersects_r(h, li.get(), lj.get()) == 1) {
        GeosGeom inter(GEOSIntersection_r(h, li.get(), lj.get()));
        double x = NAN, y = NAN;
        if (inter) {
          GeosGeom pt(GEOSPointOnSurface_r(h, inter.get()));
          if (pt) {
            GEOSGeomGetX_r(h, pt.get(), &x);
            GEOSGeomGetY_r(h, pt.get(), &y);
          }
        }
        const int a = std::min(i, j), b = std::max(i, j);
        throw InputError(fmt::format("invalid map: {} and {} touch or overlap at ({}, {})", ring_name(a), ring_name(b), x, y));
      }
    }
  }
  Box b = boxes[0];
  min_x_ = b.x0;
  min_y_ = b.y0;
  max_x_ = b.x1;
  max_y_ = b.y1;
}

int Domain::vertex_count() const {
  size_t v = border_.size();
  for (const Ring& r : holes_) v += r.size();
  return static_cast<int>(v);
}

double Domain::area() const {
  double a = signed_area(border_);
  for (const Ring& r : holes_) a += signed_area(r);  // holes are clockwise: negative
  return a;
}

PointLocation Domain::locate(Point p) const {
  bool inside = false;
  auto scan = [&](const Ring& r) {
    const size_t n = r.size();
    for (size_t i = 0; i < n; ++i) {
      const Point a = r[i], b = r[(i + 1) % n];
      // Only edges whose box holds p (p may lie on them) or that straddle p's row (half-open
      // crossing rule) need the orientation; skipping the others matters: this is O(v) per call.
      const bool in_box =
          std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
      const bool straddles = (a.y > p.y) != (b.y > p.y);
      if (!in_box && !straddles) continue;
      const Orientation o = orientation(a, b, p);
      if (in_box && o == Orientation::Collinear) return true;  // on the closed edge
      if (straddles && (b.y > a.y) == (o == Orientation::CounterClockwise)) inside = !inside;
    }
    return false;
  };
  if (scan(border_)) return PointLocation::Boundary;
  for (const Ring& r : holes_)
    if (scan(r)) return PointLocation::Boundary;
  return inside ? PointLocation::Inside : PointLocation::Outside;
}

GeosGeom Domain::to_geos() const { return polygon_to_geos(border_, holes_); }

Domain domain_from_geos(const GEOSGeometry* g, double scale) {
  GEOSContextHandle_t h = geos_context();
  if (GEOSGeomTypeId_r(h, g) != GEOS_POLYGON) throw InputError("expected a polygon geometry");
  Ring border = ring_from_geos(GEOSGetExteriorRing_r(h, g));
  std::vector<Ring> holes;
  const int nh = GEOSGetNumInteriorRings_r(h, g);
  for (int i = 0; i < nh; ++i) holes.push_back(ring_from_geos(GEOSGetInteriorRingN_r(h, g, i)));
  return Domain(std::move(border), std::move(holes), scale);
}

double Domain::magnitude() const { return std::max({std::abs(min_x_), std::abs(max_x_), std::abs(min_y_), std::abs(max_y_)}); }

double Domain::effective_radius(double r) const { return r < kMinRadius * magnitude() ? 0.0 : r; }

std::vector<Domain> Domain::inflated(double r) const {
  if (!(std::isfinite(r) && r >= 0.0)) throw InputError(fmt::format("robot radius must be a finite number >= 0, got {}", r));
  r = effective_radius(r);
  if (r == 0.0) return {*this};
  // GEOS's fillet (OffsetSegmentGenerator::addDirectedFillet) puts its vertices on the circle and
  // rounds the chord count to nearest, so a chord spans up to 1.5 x (pi / 2q): see domain.hpp.
  const double buffer = r / std::cos(3.0 * std::numbers::pi / (8.0 * kQuadSegs));
  GEOSContextHandle_t h = geos_context();
  GeosGeom poly = to_geos();
  GeosGeom res(GEOSBufferWithStyle_r(h, poly.get(), -buffer, kQuadSegs, GEOSBUF_CAP_ROUND, GEOSBUF_JOIN_ROUND, 5.0));
  if (!res || GEOSisEmpty_r(h, res.get()) == 1) throw InputError(fmt::format("robot radius {} leaves no free space", r * scale_));
  std::vector<Domain> out;
  const int type = GEOSGeomTypeId_r(h, res.get());
  if (type == GEOS_POLYGON) {
    out.push_back(domain_from_geos(res.get(), scale_));
  } else {
    const int n = GEOSGetNumGeometries_r(h, res.get());
    for (int i = 0; i < n; ++i) out.push_back(domain_from_geos(GEOSGetGeometryN_r(h, res.get(), i), scale_));
  }
  std::stable_sort(out.begin(), out.end(), [](const Domain& a, const Domain& b) { return a.area() > b.area(); });
  check_inflation(*this, out, r);
  return out;
}

}  // namespace polymtsp::geometry
