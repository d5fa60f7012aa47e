#include "polymtsp/viz/html_viewer.hpp"

#include <cairo.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <openssl/evp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/grid/lattice.hpp"
#include "polymtsp/problem/json_fields.hpp"
#include "polymtsp/problem/plan_json.hpp"
#include "polymtsp/viz/grid_image.hpp"
#include "polymtsp/viz/render.hpp"

namespace polymtsp::viz {

namespace {

using geometry::Point;
using nlohmann::json;

json point_json(Point p) { return json::array({p.x, p.y}); }

json ring_json(const geometry::Ring& r) {
  json a = json::array();
  for (const Point& p : r) a.push_back(point_json(p));
  return a;
}

std::string colour_hex(int i) {
  double r = 0, g = 0, b = 0;
  robot_colour(i, r, g, b);
  auto c = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  return fmt::format("#{:02x}{:02x}{:02x}", c(r), c(g), c(b));
}

// Optional fields of fleet plans (issue 14): absent is fine, present must be well formed.
std::optional<double> optional_time(const json& obj, const char* key, const std::string& where, const std::string& source) {
  const auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) return std::nullopt;
  if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() < 0)
    throw InputError(fmt::format("{}: {}{} must be a finite number >= 0, got {}", source, where, key, json_describe(*it)));
  return it->get<double>();
}
std::optional<Point> optional_point(const json& obj, const char* key, const std::string& where, const std::string& source) {
  const auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) return std::nullopt;
  if (!it->is_array() || it->size() != 2 || !(*it)[0].is_number() || !(*it)[1].is_number() ||
      !std::isfinite((*it)[0].get<double>()) || !std::isfinite((*it)[1].get<double>()))
    throw InputError(fmt::format("{}: {}{} must be [x, y] (2 finite numbers), got {}", source, where, key, json_describe(*it)));
  return Point{(*it)[0].get<double>(), (*it)[1].get<double>()};
}

// ---- frames.json: the epochs of a SOM run (paper Fig. 5) ----

constexpr const char* kFramesFormat = "polymtsp-frames";
constexpr int kFramesVersion = 1;

double finite_field(const json& obj, const char* key, const std::string& where, const std::string& source) {
  const auto it = obj.find(key);
  if (it == obj.end() || !it->is_number() || !std::isfinite(it->get<double>()))
    throw InputError(fmt::format("{}: {}{} must be a finite number, got {}", source, where, key,
                                 it == obj.end() ? "nothing" : json_describe(*it)));
  return it->get<double>();
}

std::vector<Point> ring_from_json(const json& j, const std::string& where, const std::string& source) {
  if (!j.is_array())
    throw InputError(fmt::format("{}: {} must be an array of [x, y] nodes, got {}", source, where, json_describe(j)));
  std::vector<Point> ring;
  for (size_t k = 0; k < j.size(); ++k) {
    const json& p = j[k];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number() || !std::isfinite(p[0].get<double>()) ||
        !std::isfinite(p[1].get<double>()))
      throw InputError(fmt::format("{}: {}[{}] must be [x, y] (2 finite numbers), got {}", source, where, k, json_describe(p)));
    ring.push_back({p[0].get<double>(), p[1].get<double>()});
  }
  return ring;
}

// A key this reader does not know is refused (unknown_key). `what`: the object's name in the
// message ("" for the document itself).
void check_keys(const json& obj, std::initializer_list<const char*> known, const std::string& what, const std::string& source) {
  if (const auto key = unknown_key(obj, known))
    throw InputError(fmt::format("{}: {}unknown key \"{}\" (known: {})", source, what.empty() ? "" : what + " has ", *key,
                                 fmt::join(known, ", ")));
}

Frame frame_from_json(const json& e, size_t i, const std::string& source) {
  const std::string where = fmt::format("epochs[{}].", i);
  if (!e.is_object()) throw InputError(fmt::format("{}: epochs[{}] must be an object, got {}", source, i, json_describe(e)));
  check_keys(e, {"epoch", "gain", "error", "rings"}, fmt::format("epochs[{}]", i), source);
  Frame f;
  const auto ep = e.find("epoch");
  if (ep == e.end() || !ep->is_number_integer() || ep->get<int64_t>() < 0 || ep->get<int64_t>() > INT32_MAX)
    throw InputError(fmt::format("{}: {}epoch must be an integer >= 0, got {}", source, where,
                                 ep == e.end() ? "nothing" : json_describe(*ep)));
  f.epoch = static_cast<int>(ep->get<int64_t>());
  f.gain = finite_field(e, "gain", where, source);
  f.error = finite_field(e, "error", where, source);
  const auto rings = e.find("rings");
  if (rings == e.end() || !rings->is_array() || rings->empty())
    throw InputError(fmt::format("{}: {}rings must be a non-empty array (one ring per robot), got {}", source, where,
                                 rings == e.end() ? "nothing" : json_describe(*rings)));
  for (size_t r = 0; r < rings->size(); ++r)
    f.rings.push_back(ring_from_json((*rings)[r], fmt::format("{}rings[{}]", where, r), source));
  return f;
}

// The occupancy grid as a data: URL PNG (viz::grid_grey_surface's greys) and where its corners
// land in the map frame (metres; for an SVG transform: the image may be rotated by the yaw).
json grid_json(const grid::GridMap& m) {
  cairo_surface_t* s = grid_grey_surface(m.grid);
  std::string png;
  const cairo_status_t st = cairo_surface_write_to_png_stream(
      s,
      [](void* closure, const unsigned char* data, unsigned int n) {
        static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), n);
        return CAIRO_STATUS_SUCCESS;
      },
      &png);
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS) throw InputError(fmt::format("grid image: {}", cairo_status_to_string(st)));
  std::string b64(4 * ((png.size() + 2) / 3) + 1, '\0');
  const int n = EVP_EncodeBlock(reinterpret_cast<unsigned char*>(b64.data()), reinterpret_cast<const unsigned char*>(png.data()),
                                static_cast<int>(png.size()));
  b64.resize(static_cast<size_t>(n));
  const grid::OccupancyGrid& g = m.grid;
  const double q = grid::kQuarter;
  // Pixel (c, r) (row 0 at the top) covers lattice [c, c+1] x [h-r-1, h-r] (viz draw_grid).
  auto corner = [&](double c, double r) { return point_json(grid::to_map_frame(g, c * q, (g.height - r) * q)); };
  return {{"png", "data:image/png;base64," + b64},
          {"width", g.width},
          {"height", g.height},
          {"top_left", corner(0, 0)},
          {"top_right", corner(g.width, 0)},
          {"bottom_left", corner(0, g.height)}};
}

// One robot of the page: its colour, route, goals (visit order, input index), length, time and
// the speed the animation moves it at (world units per second).
json robot_json(const problem::PlanTour& t, const json& tj, int i, const ViewerMap* map, const std::string& source) {
  const std::string where = fmt::format("tours[{}].", i);
  const std::optional<double> time = optional_time(tj, "time", where, source);
  json r = {{"index", i}, {"colour", colour_hex(i)}, {"length", t.length}, {"path", ring_json(t.path)}};
  r["name"] = tj.contains("robot") && (tj["robot"].is_string() || tj["robot"].is_number()) ? tj["robot"] : json(i + 1);
  if (time) r["time"] = *time;
  // A tour that takes no time has nowhere to move: speed 1 keeps the animation finite.
  r["speed"] = time && *time > 0 ? t.length / *time : 1.0;
  if (auto p = optional_point(tj, "start", where, source)) r["start"] = point_json(*p);
  if (auto p = optional_point(tj, "end", where, source)) r["end"] = point_json(*p);
  json goals = json::array();
  for (size_t k = 0; k < t.cities.size(); ++k) {
    Point g{};
    if (k < t.goals.size())
      g = t.goals[k];
    else if (map && t.cities[k] >= 0 && static_cast<size_t>(t.cities[k]) < map->cities.size())
      g = map->cities[static_cast<size_t>(t.cities[k])];
    else
      continue;  // a version-1 plan without (or beyond) its map's cities: no position to draw
    goals.push_back({{"p", point_json(g)}, {"order", k + 1}, {"input", t.cities[k]}});
  }
  r["goals"] = std::move(goals);
  return r;
}

// The bounding box of what the page draws (map units), for the scale bar.
double drawn_width(const problem::PlanFile& plan, const ViewerMap* map) {
  double x0 = INFINITY, x1 = -INFINITY;
  auto grow = [&](Point p) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
  };
  if (map)
    for (const Point& p : map->border) grow(p);
  grow(plan.depot);
  for (const auto& t : plan.tours)
    for (const Point& p : t.path) grow(p);
  return std::max(x1 - x0, 1e-9);
}

// The epochs for the page's slider, each checked to have one ring per robot of the plan.
json frames_page_json(const Frames& frames, size_t robots) {
  json a = json::array();
  for (size_t i = 0; i < frames.epochs.size(); ++i) {
    const Frame& f = frames.epochs[i];
    if (f.rings.size() != robots)
      throw InputError(
          fmt::format("{}: epochs[{}].rings has {} ring(s), the plan has {} robot(s)", frames.source, i, f.rings.size(), robots));
    json rings = json::array();
    for (const auto& r : f.rings) rings.push_back(ring_json(r));
    a.push_back({{"epoch", f.epoch}, {"gain", f.gain}, {"error", f.error}, {"rings", std::move(rings)}});
  }
  return a;
}

// Everything the page's script draws, as one JSON document.
json page_data(const json& doc, const problem::PlanFile& plan, const ViewerMap* map, const std::string& source,
               const std::string& title, const Frames* frames) {
  json d = {{"title", title},      {"solver", plan.solver},         {"unit", plan.world_unit},
            {"scale", plan.scale}, {"max_length", plan.max_length}, {"depot", point_json(plan.depot)}};
  if (auto t = optional_time(doc, "max_time", "", source)) d["max_time"] = *t;
  const ScaleBar bar = round_scale_bar(drawn_width(plan, map) * plan.scale / 4, plan.world_unit);
  d["scale_bar"] = {{"world", bar.world_length}, {"label", bar.label}};
  d["border"] = map && !map->border.empty() ? ring_json(map->border) : json();
  d["holes"] = json::array();
  if (map)
    for (const auto& h : map->holes) d["holes"].push_back(ring_json(h));
  d["grid"] = map && map->grid ? grid_json(*map->grid) : json();
  d["robots"] = json::array();
  for (size_t i = 0; i < plan.tours.size(); ++i)
    d["robots"].push_back(robot_json(plan.tours[i], doc["tours"][i], static_cast<int>(i), map, source));
  d["frames"] = frames ? frames_page_json(*frames, plan.tours.size()) : json();
  return d;
}

// JSON text for inside <script>: every "<" becomes the JSON escape \u003c (a "<" can only stand
// inside a JSON string), so neither "</script" nor "<!--<script" in a name or title can end or
// re-open the script element.
std::string script_safe(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) o += c == '<' ? std::string("\\u003c") : std::string(1, c);
  return o;
}
std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '&':
        o += "&amp;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

constexpr const char* kStyle = R"CSS(
body{font:14px sans-serif;margin:0;display:flex;gap:12px;padding:10px;background:#fafafa}
#view{background:#fff;border:1px solid #ccc;flex:none}
#side{width:320px;flex:none}
#clock{display:inline-block;min-width:80px}
#side h1{font-size:16px;margin:0 0 8px}
.legend-item{display:flex;align-items:center;gap:6px;margin:3px 0}
.swatch{width:18px;height:6px;display:inline-block}
#tip{position:fixed;pointer-events:none;background:#333;color:#fff;padding:3px 6px;border-radius:3px;font-size:12px;display:none}
#controls{margin-top:10px}
#slider{width:220px}
#epochs{margin-top:10px}
#epoch-slider{width:220px}
.goal text{font-size:10px;fill:#000;pointer-events:none}
)CSS";

// The page's script: draws the data of #plan-data into the SVG, wires legend toggles, hover,
// play and slider, honours #t=end / #t=SECONDS, and writes the self-check.
constexpr const char* kScript = R"JS(
(function () {
  const D = JSON.parse(document.getElementById('plan-data').textContent);
  const NS = 'http://www.w3.org/2000/svg';
  const svg = document.getElementById('view');
  const PAD = 24, WIDTH = 900;
  // Bounding box of the map (or the routes), map units; y up in the map, down on the screen.
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  const grow = (p) => { x0 = Math.min(x0, p[0]); x1 = Math.max(x1, p[0]); y0 = Math.min(y0, p[1]); y1 = Math.max(y1, p[1]); };
  if (D.border) D.border.forEach(grow);
  grow(D.depot);
  D.robots.forEach((r) => r.path.forEach(grow));
  if (D.frames) D.frames.forEach((f) => f.rings.forEach((ring) => ring.forEach(grow)));
  const s = (WIDTH - 2 * PAD) / Math.max(x1 - x0, y1 - y0, 1e-9);
  const H = Math.ceil((y1 - y0) * s + 2 * PAD + 30);
  svg.setAttribute('width', WIDTH); svg.setAttribute('height', H);
  svg.setAttribute('viewBox', '0 0 ' + WIDTH + ' ' + H);
  const X = (p) => PAD + (p[0] - x0) * s, Y = (p) => PAD + (y1 - p[1]) * s;
  const fmt = (v) => Math.round(v * 1000) / 1000;
  const pts = (ring) => ring.map((p) => fmt(X(p)) + ',' + fmt(Y(p))).join(' ');
  const el = (tag, attrs, parent) => {
    const e = document.createElementNS(NS, tag);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    (parent || svg).appendChild(e);
    return e;
  };

  // Map: obstacles grey (the whole box), free space white, holes grey again; over a grid image
  // only outlines, so its cells show.
  if (D.grid) {
    const g = D.grid, tl = [X(g.top_left), Y(g.top_left)], tr = [X(g.top_right), Y(g.top_right)], bl = [X(g.bottom_left), Y(g.bottom_left)];
    const m = [(tr[0] - tl[0]) / g.width, (tr[1] - tl[1]) / g.width, (bl[0] - tl[0]) / g.height, (bl[1] - tl[1]) / g.height, tl[0], tl[1]];
    el('image', {href: g.png, width: g.width, height: g.height, transform: 'matrix(' + m.join(' ') + ')', style: 'image-rendering:pixelated', id: 'grid-image'});
  }
  if (D.border) {
    el('polygon', {points: pts(D.border), fill: D.grid ? 'none' : '#fff', stroke: '#555', 'stroke-width': 1.5, class: 'free-space'});
    D.holes.forEach((h) => el('polygon', {points: pts(h), fill: D.grid ? 'none' : '#bbb', stroke: '#555', 'stroke-width': 1, class: 'obstacle'}));
    if (!D.grid) svg.insertBefore(el('rect', {x: 0, y: 0, width: WIDTH, height: H, fill: '#ddd'}), svg.firstChild);
  }

  // Routes, arrows, goals, starts and markers, one group per robot (toggled by the legend).
  const tip = document.getElementById('tip');
  const groups = [], markers = [], cum = [];
  D.robots.forEach((r, i) => {
    const g = el('g', {class: 'robot', 'data-robot': i});
    groups.push(g);
    el('polyline', {points: pts(r.path), fill: 'none', stroke: r.colour, 'stroke-width': 3, 'stroke-linejoin': 'round', class: 'route', 'data-robot': i}, g);
    const c = [0];  // cumulative length along the path, map units
    for (let k = 1; k < r.path.length; k++) c.push(c[k - 1] + Math.hypot(r.path[k][0] - r.path[k - 1][0], r.path[k][1] - r.path[k - 1][1]));
    cum.push(c);
    const total = c[c.length - 1];
    for (const f of [1 / 6, 1 / 2, 5 / 6]) {  // direction arrows evenly spaced by length
      if (total <= 0) break;
      const a = at(r.path, c, f * total), b = at(r.path, c, Math.min(total, f * total + total * 1e-3));
      const ang = Math.atan2(Y(b) - Y(a), X(b) - X(a)) * 180 / Math.PI;
      el('path', {d: 'M -7 -5 L 5 0 L -7 5 z', fill: r.colour, transform: 'translate(' + fmt(X(a)) + ' ' + fmt(Y(a)) + ') rotate(' + fmt(ang) + ')', class: 'arrow'}, g);
    }
    r.goals.forEach((q) => {
      const gg = el('g', {class: 'goal', 'data-robot': i, 'data-order': q.order, 'data-input': q.input}, g);
      el('circle', {cx: fmt(X(q.p)), cy: fmt(Y(q.p)), r: 7, fill: '#fff', stroke: r.colour, 'stroke-width': 2}, gg);
      const t = el('text', {x: fmt(X(q.p)), y: fmt(Y(q.p) + 3.5), 'text-anchor': 'middle'}, gg);
      t.textContent = q.order;
      const msg = 'robot ' + r.name + ', goal ' + q.order + ' of ' + r.goals.length + ', input city ' + q.input;
      el('title', {}, gg).textContent = msg;
      gg.addEventListener('mouseenter', (ev) => { tip.textContent = msg; tip.style.display = 'block'; tip.style.left = (ev.clientX + 12) + 'px'; tip.style.top = (ev.clientY + 12) + 'px'; });
      gg.addEventListener('mouseleave', () => { tip.style.display = 'none'; });
    });
    if (r.start) el('path', {d: 'M 0 -9 L 8 6 L -8 6 z', fill: r.colour, stroke: '#000', transform: 'translate(' + fmt(X(r.start)) + ' ' + fmt(Y(r.start)) + ')', class: 'start'}, g);
  });
  // SOM epochs (paper Fig. 5): one thin line per robot through its ring's nodes, drawn over the
  // routes; the epoch slider (1..number of epochs) picks the epoch. A closed tour's ring is a
  // cycle (polygon); an open or fixed-end route's is a chain (polyline), as the SOM treats them.
  const closedRoute = (r) => r.path.length > 1 && r.path[0][0] === r.path[r.path.length - 1][0] && r.path[0][1] === r.path[r.path.length - 1][1];
  const rings = D.frames ? D.robots.map((r, i) => el(closedRoute(r) ? 'polygon' : 'polyline', {fill: 'none', stroke: r.colour, 'stroke-width': 1.2, 'stroke-opacity': 0.8, class: 'ring', 'data-robot': i}, groups[i])) : [];
  let epoch = 0;  // index into D.frames
  function showEpoch(k) {
    epoch = Math.min(D.frames.length - 1, Math.max(0, k));
    const f = D.frames[epoch];
    rings.forEach((e, i) => e.setAttribute('points', pts(f.rings[i])));
    document.getElementById('epoch-slider').value = epoch + 1;
    document.getElementById('epoch-label').textContent = 'epoch ' + f.epoch + ' (' + (epoch + 1) + ' of ' + D.frames.length + '): G = ' + f.gain.toPrecision(4) + ', error = ' + f.error.toPrecision(4);
    selfCheck();
  }
  if (D.frames) {
    const box = document.createElement('div');
    box.id = 'epochs';
    const sl = document.createElement('input');
    sl.type = 'range'; sl.id = 'epoch-slider'; sl.min = 1; sl.max = D.frames.length; sl.step = 1; sl.value = 1;
    sl.addEventListener('input', () => showEpoch(Number(sl.value) - 1));
    const lab = document.createElement('div'); lab.id = 'epoch-label';
    box.append('SOM rings by epoch: ', sl, lab);
    document.getElementById('controls').after(box);
  }
  el('rect', {x: fmt(X(D.depot) - 7), y: fmt(Y(D.depot) - 7), width: 14, height: 14, fill: '#000', class: 'depot'}).appendChild(document.createElementNS(NS, 'title')).textContent = 'depot';
  // The moving robots above everything else (the depot included, where they all start).
  D.robots.forEach((r, i) => markers.push(el('circle', {r: 8, fill: r.colour, stroke: '#000', 'stroke-width': 2, class: 'marker', 'data-robot': i})));

  // Scale bar (world units) in the lower-left corner.
  const barPx = D.scale_bar.world / D.scale * s;
  el('line', {x1: PAD, y1: H - 14, x2: fmt(PAD + barPx), y2: H - 14, stroke: '#000', 'stroke-width': 3, class: 'scale-bar', 'data-world': D.scale_bar.world});
  const bl = el('text', {x: fmt(PAD + barPx + 6), y: H - 10, 'font-size': 12});
  bl.textContent = D.scale_bar.label;

  // Legend with per-robot toggles.
  const legend = document.getElementById('legend');
  D.robots.forEach((r, i) => {
    const row = document.createElement('label');
    row.className = 'legend-item';
    const cb = document.createElement('input');
    cb.type = 'checkbox'; cb.checked = true; cb.className = 'toggle'; cb.dataset.robot = i;
    cb.addEventListener('change', () => { groups[i].style.display = markers[i].style.display = cb.checked ? '' : 'none'; });
    const sw = document.createElement('span'); sw.className = 'swatch'; sw.style.background = r.colour;
    const tx = document.createElement('span');
    tx.className = 'legend-length'; tx.dataset.robot = i; tx.dataset.length = String(r.length);
    if (r.time !== undefined) tx.dataset.time = String(r.time);
    tx.textContent = 'robot ' + r.name + ': ' + r.length.toFixed(2) + ' ' + D.unit + (r.time !== undefined ? ', ' + r.time.toFixed(2) + ' s' : '') + ' (' + r.goals.length + ' goals)';
    row.append(cb, sw, tx);
    legend.appendChild(row);
  });
  const sum = document.createElement('div');
  sum.textContent = D.solver + ': L = ' + D.max_length.toFixed(3) + ' ' + D.unit + (D.max_time !== undefined ? ', max time ' + D.max_time.toFixed(2) + ' s' : '');
  legend.appendChild(sum);
  const dep = document.createElement('div');
  dep.textContent = '\u25a0 depot' + (D.robots.some((r) => r.start) ? ', \u25b2 robot starts' : '');
  legend.appendChild(dep);

  // Animation: robot i is at arc length min(t * speed_i, length_i) (world units) of its path.
  function at(path, c, d) {
    let k = 1;
    while (k < c.length - 1 && c[k] < d) k++;
    const seg = c[k] - c[k - 1], f = seg > 0 ? Math.min(1, Math.max(0, (d - c[k - 1]) / seg)) : 1;
    return [path[k - 1][0] + f * (path[k][0] - path[k - 1][0]), path[k - 1][1] + f * (path[k][1] - path[k - 1][1])];
  }
  const duration = (r) => r.length / r.speed;
  const T = Math.max(0, ...D.robots.map(duration));
  const slider = document.getElementById('slider'), clock = document.getElementById('clock');
  let t = 0;
  function place(nt) {
    t = Math.min(T, Math.max(0, nt));
    D.robots.forEach((r, i) => {
      const c = cum[i];
      const d = r.length > 0 ? Math.min(c[c.length - 1], t * r.speed / r.length * c[c.length - 1]) : 0;
      const p = r.path.length > 1 ? at(r.path, c, d) : r.path[0];
      markers[i].setAttribute('cx', fmt(X(p))); markers[i].setAttribute('cy', fmt(Y(p)));
    });
    slider.value = T > 0 ? Math.round(1000 * t / T) : 0;
    clock.textContent = 't = ' + t.toFixed(2) + ' s';
    selfCheck();
  }
  slider.addEventListener('input', () => place(slider.value / 1000 * T));
  let playing = false, last = 0;
  const play = document.getElementById('play');
  play.addEventListener('click', () => {
    playing = !playing; play.textContent = playing ? 'pause' : 'play';
    if (playing && t >= T) place(0);
    last = performance.now();
    requestAnimationFrame(step);
  });
  function step(now) {  // the whole run plays in about 10 s of real time
    if (!playing) return;
    place(t + (now - last) / 1000 * T / 10); last = now;
    if (t >= T) { playing = false; play.textContent = 'play'; return; }
    requestAnimationFrame(step);
  }

  // Self-check for tests: what the DOM holds, measured from the DOM.
  function selfCheck() {
    const out = {
      robots: D.robots.length,
      routes: svg.querySelectorAll('polyline.route').length,
      legend_lengths: Array.from(document.querySelectorAll('.legend-length')).map((e) => Number(e.dataset.length)),
      goals: D.robots.map((r, i) => svg.querySelectorAll('g.goal[data-robot="' + i + '"]').length),
      t: t, t_end: T,
      markers: markers.map((m) => [Number(m.getAttribute('cx')), Number(m.getAttribute('cy'))]),
    };
    if (D.frames) {
      out.epochs = D.frames.length;
      out.epoch = D.frames[epoch].epoch;
      out.epoch_slider = {value: Number(document.getElementById('epoch-slider').value), max: Number(document.getElementById('epoch-slider').max)};
      out.ring_nodes = rings.map((e) => (e.getAttribute('points') || '').split(' ').filter((x) => x).length);
    }
    let e = document.getElementById('polymtsp-selfcheck');
    if (!e) { e = document.createElement('pre'); e.id = 'polymtsp-selfcheck'; e.style.display = 'none'; document.body.appendChild(e); }
    e.textContent = JSON.stringify(out);
  }
  const h = /^#t=(end|[0-9.eE+-]+)$/.exec(location.hash);
  place(h ? (h[1] === 'end' ? T : Number(h[1])) : 0);
  // #epoch=last / #epoch=N (1-based slider position) for tests and links.
  const he = /^#epoch=(last|[0-9]+)$/.exec(location.hash);
  if (D.frames) showEpoch(he ? (he[1] === 'last' ? D.frames.length - 1 : Number(he[1]) - 1) : 0);
})();
)JS";

}  // namespace

std::string frames_json_text(const std::vector<Frame>& epochs) {
  json a = json::array();
  for (const Frame& f : epochs) {
    json rings = json::array();
    for (const auto& r : f.rings) rings.push_back(ring_json(r));
    a.push_back({{"epoch", f.epoch}, {"gain", f.gain}, {"error", f.error}, {"rings", std::move(rings)}});
  }
  return json{{"format", kFramesFormat}, {"version", kFramesVersion}, {"epochs", std::move(a)}}.dump() + "\n";
}

Frames frames_from_json(const std::string& text, const std::string& source) {
  json doc;
  try {
    doc = parse_json_document(text);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", source, e.what()));
  }
  if (!doc.is_object()) throw InputError(fmt::format("{}: must be a JSON object (frames.json of solve --frames)", source));
  if (doc.value("format", json()) != kFramesFormat)
    throw InputError(fmt::format("{}: format must be \"{}\", got {}", source, kFramesFormat,
                                 doc.contains("format") ? json_describe(doc["format"]) : "nothing"));
  if (doc.value("version", json()) != kFramesVersion)
    throw InputError(fmt::format("{}: version must be {}, got {}", source, kFramesVersion,
                                 doc.contains("version") ? json_describe(doc["version"]) : "nothing"));
  check_keys(doc, {"format", "version", "epochs"}, "", source);
  const auto epochs = doc.find("epochs");
  if (epochs == doc.end() || !epochs->is_array() || epochs->empty())
    throw InputError(fmt::format("{}: epochs must be a non-empty array, got {}", source,
                                 epochs == doc.end() ? "nothing" : json_describe(*epochs)));
  Frames f;
  f.source = source;
  for (size_t i = 0; i < epochs->size(); ++i) f.epochs.push_back(frame_from_json((*epochs)[i], i, source));
  return f;
}

std::string plan_viewer_html(const json& doc, const std::string& source, const ViewerMap* map, const std::string& title,
                             const Frames* frames) {
  const problem::PlanFile plan = problem::plan_from_json(doc, source);
  const json data = page_data(doc, plan, map, source, title, frames);
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{0}</title>\n<style>{1}</style>\n</head>\n"
      "<body>\n<svg id=\"view\" xmlns=\"http://www.w3.org/2000/svg\"></svg>\n<div id=\"side\">\n<h1>{0}</h1>\n"
      "<div id=\"legend\"></div>\n<div id=\"controls\"><button id=\"play\">play</button> <input id=\"slider\" type=\"range\" "
      "min=\"0\" max=\"1000\" value=\"0\"> <span id=\"clock\"></span></div>\n"
      "<p style=\"font-size:12px;color:#555\">Lengths in {2} (world units); hover a goal for its robot, order and input "
      "index.</p>\n</div>\n<div id=\"tip\"></div>\n"
      "<script type=\"application/json\" id=\"plan-data\">{3}</script>\n<script>{4}</script>\n</body>\n</html>\n",
      html_escape(title), kStyle, html_escape(plan.world_unit), script_safe(data.dump()), kScript);
}

}  // namespace polymtsp::viz
