#include "polymtsp/problem/fleet.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <string_view>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/problem/json_fields.hpp"

namespace polymtsp::problem {

namespace {

std::string located(const std::string& source, const std::string& msg) {
  return source.empty() ? msg : fmt::format("{}: {}", source, msg);
}

// The speed limits (kMinSpeed..kMaxSpeed, a factor kMaxSpeedRatio between robots), with each
// speed named by `name(i)` as the user stated it (a fleet file's field or a --speeds value).
// Route times length x scale / speed must stay finite and comparable: the solvers add and
// compare them in one number format (hgs: float sums with a relative tolerance).
void check_speed_limits(const std::vector<double>& speeds, const std::function<std::string(size_t)>& name,
                        const std::string& source) {
  for (size_t i = 0; i < speeds.size(); ++i)
    if (speeds[i] < kMinSpeed || speeds[i] > kMaxSpeed)
      throw InputError(located(source, fmt::format("{} must be in [{:g}, {:g}] world units per second, got {}", name(i),
                                                   kMinSpeed, kMaxSpeed, speeds[i])));
  const auto [slow, fast] = std::minmax_element(speeds.begin(), speeds.end());
  if (*fast > kMaxSpeedRatio * *slow)
    throw InputError(
        located(source, fmt::format("{} ({}) and {} ({}) differ by more than a factor {:g}", name(slow - speeds.begin()), *slow,
                                    name(fast - speeds.begin()), *fast, kMaxSpeedRatio)));
}

}  // namespace

void check_fleet(const Fleet& fleet, const std::string& source) {
  if (fleet.robots.empty()) throw InputError(located(source, "robots must hold at least one robot"));
  std::set<std::string> names;
  for (size_t i = 0; i < fleet.robots.size(); ++i) {
    const Robot& r = fleet.robots[i];
    const std::string at = fmt::format("robots[{}]", i);
    if (r.start && !geometry::acceptable_coordinates(*r.start))
      throw InputError(
          located(source, fmt::format("{}.start has a non-finite or huge coordinate ({}, {})", at, r.start->x, r.start->y)));
    if (r.end == EndKind::Point && !geometry::acceptable_coordinates(r.end_point))
      throw InputError(
          located(source, fmt::format("{}.end has a non-finite or huge coordinate ({}, {})", at, r.end_point.x, r.end_point.y)));
    if (!(std::isfinite(r.speed) && r.speed > 0))
      throw InputError(located(source, fmt::format("{}.speed must be a positive finite number, got {}", at, r.speed)));
    if (!(r.max_length > 0) || std::isnan(r.max_length))
      throw InputError(located(source, fmt::format("{}.max_length must be a positive number, got {}", at, r.max_length)));
    if (!r.name.empty() && !names.insert(r.name).second)
      throw InputError(located(source, fmt::format("{}.name \"{}\" is used by an earlier robot", at, r.name)));
  }
  std::vector<double> speeds;
  for (const Robot& r : fleet.robots) speeds.push_back(r.speed);
  check_speed_limits(
      speeds, [](size_t i) { return fmt::format("robots[{}].speed", i); }, source);
}

namespace {

// Strict reading of one robot object of a fleet file; every message names the JSON path.
class RobotReader {
 public:
  RobotReader(const std::string& source, size_t index) : source_(source), at_(fmt::format("robots[{}]", index)) {}

  Robot read(const nlohmann::json& j) const {
    if (!j.is_object()) fail("", "an object", j);
    static constexpr std::initializer_list<const char*> kKeys = {"name", "start", "end", "max_length", "speed"};
    if (const auto key = unknown_key(j, kKeys))
      throw InputError(
          located(source_, fmt::format("{} has unknown field \"{}\" (known: {})", at_, *key, fmt::join(kKeys, ", "))));
    Robot r;
    r.start_label = located(source_, at_ + ".start");
    r.end_label = located(source_, at_ + ".end");
    if (const auto it = j.find("name"); it != j.end()) {
      if (!it->is_string() || it->get<std::string>().empty()) fail(".name", "a non-empty string", *it);
      r.name = it->get<std::string>();
    }
    if (const auto it = j.find("start"); it != j.end()) r.start = point(*it, ".start", "[x, y] (2 numbers)");
    if (const auto it = j.find("end"); it != j.end()) read_end(*it, r);
    if (const auto it = j.find("max_length"); it != j.end() && !it->is_null()) {
      if (!it->is_number() || !(it->get<double>() > 0)) fail(".max_length", "a positive number or null (no limit)", *it);
      r.max_length = it->get<double>();
    }
    if (const auto it = j.find("speed"); it != j.end()) {
      if (!it->is_number() || !(it->get<double>() > 0)) fail(".speed", "a positive finite number", *it);
      r.speed = it->get<double>();
    }
    return r;
  }

 private:
  [[noreturn]] void fail(const std::string& field, const std::string& expected, const nlohmann::json& got) const {
    throw InputError(located(source_, fmt::format("{}{} must be {}, got {}", at_, field, expected, json_describe(got))));
  }

  Point point(const nlohmann::json& j, const std::string& field, const std::string& expected) const {
    // The JSON parser refuses NaN and overflowing literals: numbers here are finite.
    if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number()) fail(field, expected, j);
    return {j[0].get<double>(), j[1].get<double>()};
  }

  void read_end(const nlohmann::json& j, Robot& r) const {
    const char* expected = "\"start\", \"open\" or [x, y]";
    if (j.is_string()) {
      const std::string s = j.get<std::string>();
      if (s == "start")
        r.end = EndKind::Start;
      else if (s == "open")
        r.end = EndKind::Open;
      else
        fail(".end", expected, j);
      return;
    }
    r.end = EndKind::Point;
    r.end_point = point(j, ".end", expected);
  }

  const std::string& source_;
  std::string at_;
};

}  // namespace

Fleet fleet_from_json(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = parse_json_document(text);
  } catch (const InputError& e) {
    throw InputError(located(source, e.what()));
  }
  return fleet_from_document(j, source);
}

Fleet fleet_from_document(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) throw InputError(located(source, "the fleet must be a JSON object {\"robots\": [...]}"));
  if (const auto key = unknown_key(j, {"robots"}))
    throw InputError(located(source, fmt::format("unknown field \"{}\" (known: robots)", *key)));
  const auto it = j.find("robots");
  if (it == j.end()) throw InputError(located(source, "robots is missing"));
  if (!it->is_array() || it->empty())
    throw InputError(located(source, fmt::format("robots must be a non-empty array of robots, got {}",
                                                 it->is_array() ? "an empty array" : json_describe(*it))));
  Fleet f;
  for (size_t i = 0; i < it->size(); ++i) f.robots.push_back(RobotReader(source, i).read((*it)[i]));
  check_fleet(f, source);
  return f;
}

bool any_set(const FleetLists& l) { return l.starts || l.ends || l.max_length || l.speeds; }

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  for (size_t from = 0;;) {
    const size_t at = s.find(sep, from);
    out.push_back(trim(s.substr(from, at == std::string_view::npos ? std::string_view::npos : at - from)));
    if (at == std::string_view::npos) return out;
    from = at + 1;
  }
}

// A plain decimal number (std::from_chars), finite; `what` names it in the message.
double number(std::string_view s, const std::string& what) {
  double v = 0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v))
    throw InputError(fmt::format("{}: bad number '{}'", what, s));
  return v;
}

// "x,y;x,y;..." -> points; messages name "NAME point I" (1-based, as the user counts them).
std::vector<Point> point_list(const std::string& text, const std::string& name) {
  std::vector<Point> pts;
  const auto items = split(text, ';');
  for (size_t i = 0; i < items.size(); ++i) {
    const std::string what = fmt::format("{} point {}", name, i + 1);
    const auto xy = split(items[i], ',');
    if (xy.size() != 2) throw InputError(fmt::format("{} must be x,y, got '{}'", what, items[i]));
    const Point p{number(xy[0], what), number(xy[1], what)};
    if (!geometry::acceptable_coordinates(p)) throw InputError(fmt::format("{} has a huge coordinate ({}, {})", what, p.x, p.y));
    pts.push_back(p);
  }
  return pts;
}

// The fleet size the lists imply (FleetLists::robots, else the first list's count).
size_t fleet_size(const FleetLists& l, const std::vector<Point>& starts, const std::vector<Point>& ends) {
  if (l.robots) {
    if (static_cast<size_t>(*l.robots) < starts.size())
      throw InputError(
          fmt::format("{}robots {} is fewer than the {} points of {}starts", l.prefix, *l.robots, starts.size(), l.prefix));
    return static_cast<size_t>(*l.robots);
  }
  if (!starts.empty()) return starts.size();
  if (!ends.empty()) return ends.size();
  if (l.speeds) return split(*l.speeds, ';').size();
  throw InputError(fmt::format("{}robots is needed: no {}starts, {}ends points or {}speeds say how many robots", l.prefix,
                               l.prefix, l.prefix, l.prefix));
}

}  // namespace

Fleet fleet_from_lists(const FleetLists& l) {
  const std::string starts_name = l.prefix + "starts", ends_name = l.prefix + "ends";
  const std::vector<Point> starts = l.starts ? point_list(*l.starts, starts_name) : std::vector<Point>{};
  const bool end_keyword = l.ends && (*l.ends == "start" || *l.ends == "open");
  const std::vector<Point> ends = l.ends && !end_keyword ? point_list(*l.ends, ends_name) : std::vector<Point>{};
  const size_t k = fleet_size(l, starts, ends);
  if (!ends.empty() && ends.size() != k)
    throw InputError(fmt::format("{} must be start, open or {} points (one per robot), got {}", ends_name, k, ends.size()));
  Fleet f;
  f.robots.resize(k);
  for (size_t i = 0; i < k; ++i) {
    Robot& r = f.robots[i];
    if (i < starts.size()) r.start = starts[i];
    r.start_label =
        i < starts.size() ? fmt::format("{} point {}", starts_name, i + 1) : fmt::format("robot {} (at the depot)", i + 1);
    if (end_keyword) r.end = *l.ends == "open" ? EndKind::Open : EndKind::Start;
    if (!ends.empty()) {
      r.end = EndKind::Point;
      r.end_point = ends[i];
    }
    r.end_label = fmt::format("{} point {}", ends_name, i + 1);
  }
  if (l.max_length) {
    if (!(*l.max_length > 0) || !std::isfinite(*l.max_length))
      throw InputError(fmt::format("{}max-length must be a positive number, got {}", l.prefix, *l.max_length));
    for (Robot& r : f.robots) r.max_length = *l.max_length;
  }
  if (l.speeds) {
    const auto vs = split(*l.speeds, ';');
    if (vs.size() != k)
      throw InputError(fmt::format("{}speeds must have {} values (one per robot), got {}", l.prefix, k, vs.size()));
    for (size_t i = 0; i < k; ++i) {
      const std::string what = fmt::format("{}speeds value {}", l.prefix, i + 1);
      const double v = number(vs[i], what);
      if (!(v > 0)) throw InputError(fmt::format("{} must be a positive number, got {}", what, vs[i]));
      f.robots[i].speed = v;
    }
    std::vector<double> speeds;
    for (const Robot& r : f.robots) speeds.push_back(r.speed);
    check_speed_limits(
        speeds, [&](size_t i) { return fmt::format("{}speeds value {}", l.prefix, i + 1); }, "");
  }
  return f;
}

}  // namespace polymtsp::problem
