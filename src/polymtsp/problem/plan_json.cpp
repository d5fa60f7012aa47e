#include "polymtsp/problem/plan_json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/problem/json_fields.hpp"
#include "polymtsp/text/sha256.hpp"
#include "polymtsp/text/utf8.hpp"
#include "polymtsp/version.hpp"

namespace polymtsp::problem {

namespace {

// path_goal of a tour: per path point the position in `goals` of the goal visited there, or -1.
// The path passes its goals in order at their exact coordinates (build_solution joins exact
// shortest paths between consecutive cities; validate checks it), so the first match after the
// previous goal is taken: if a goal's coordinates also occur as a bend of the leg leading to it,
// the robot is at the goal there already.
std::vector<int> goal_positions(const std::vector<Point>& path, const std::vector<Point>& goals) {
  std::vector<int> out(path.size(), -1);
  size_t pos = 1;  // path[0] is the depot
  for (size_t g = 0; g < goals.size(); ++g, ++pos) {
    while (pos < path.size() && !geometry::same_coordinates(path[pos], goals[g])) ++pos;
    if (pos >= path.size()) throw std::logic_error(fmt::format("plan_to_json: the path misses goal {}", g));
    out[pos] = static_cast<int>(g);
  }
  return out;
}

// The version-2 fields that describe where the plan is valid (docs/PLAN_FORMAT.md).
void add_provenance(nlohmann::json& j, const Problem& pr) {
  j["format"] = kPlanFormat;
  j["format_version"] = pr.fleet_is_special() ? kPlanFormatVersion : kPlanFormatVersionPlain;
  j["polymtsp_version"] = kVersion;
  // Both null when the map was not read from a file (parsed text): there is no file to name.
  const bool from_file = !pr.input().sha256.empty();
  j["map_file"] = from_file
                      ? nlohmann::json(text::escape_invalid_utf8(std::filesystem::path(pr.input().source).filename().string()))
                      : nlohmann::json(nullptr);
  j["map_sha256"] = from_file ? nlohmann::json(pr.input().sha256) : nlohmann::json(nullptr);
  j["robot_radius"] = pr.robot_radius();
  j["world_unit"] = pr.input().world_unit.empty() ? std::string(kDefaultWorldUnit) : pr.input().world_unit;
}

nlohmann::json point_json(Point p) { return {p.x, p.y}; }

// Version 3: the fleet each tour was planned for (docs/PLAN_FORMAT.md).
void add_fleet(nlohmann::json& j, const Problem& pr, const Solution& s) {
  const auto fleet = pr.robot_specs(static_cast<int>(s.tours.size()));
  const Point o = pr.origin();
  j["max_time"] = s.max_time();
  j["feasible"] = over_limit_message(pr, s, fleet, "").empty();
  j["lower_bound_kind"] = "fleet: max(route through one goal alone, start-end, MST'/sum of speeds), seconds";
  for (size_t r = 0; r < s.tours.size(); ++r) {
    nlohmann::json& tj = j["tours"][r];
    const solvers::RobotSpec& rs = fleet[r];
    const std::string name = pr.robot_name(static_cast<int>(r));
    tj["robot"] = name.empty() ? nlohmann::json(r) : nlohmann::json(text::escape_invalid_utf8(name));
    tj["start"] = point_json(pr.oracle_points()[rs.start] + o);
    tj["end"] = rs.open() ? nlohmann::json(nullptr) : point_json(pr.oracle_points()[rs.end] + o);
    tj["time"] = s.tours[r].time;
    tj["speed"] = rs.speed;
    tj["length_limit"] = std::isfinite(rs.max_length) ? nlohmann::json(rs.max_length) : nlohmann::json(nullptr);
  }
}

}  // namespace

nlohmann::json plan_to_json(const Problem& pr, const Solution& s, const PlanMeta& meta) {
  nlohmann::json j;
  add_provenance(j, pr);
  j["problem"] = text::escape_invalid_utf8(pr.name());  // file names and NAME= need not be UTF-8
  j["solver"] = meta.solver;
  j["seed"] = meta.seed;
  j["robots"] = meta.robots;
  j["scale"] = pr.scale();
  // Coordinates in the input's own frame: the Problem computes relative to its local origin.
  // Map vertices come back exactly; computed points round to the doubles at the map's offset.
  const Point o = pr.origin(), depot = pr.depot() + o;
  j["depot"] = {depot.x, depot.y};
  j["depot_input_city"] = pr.depot_is_input_city() ? nlohmann::json(pr.depot_input_index()) : nlohmann::json(nullptr);
  j["max_length"] = s.max_length();
  j["total_length"] = s.total_length();
  j["cq"] = s.cq();
  j["lower_bound"] = meta.lower_bound;
  j["lower_bound_kind"] = "max(max_i 2 d(depot,c_i), MST/k)";
  j["time_s"] = meta.time_s >= 0 ? nlohmann::json(meta.time_s) : nlohmann::json(nullptr);
  j["iterations"] = meta.iterations;
  j["status"] = meta.status;
  j["cities"] = static_cast<int>(pr.input_cities().size());
  nlohmann::json tours = nlohmann::json::array();
  for (const Tour& t : s.tours) {
    nlohmann::json tj;
    std::vector<int> ids;
    for (int c : t.cities) ids.push_back(pr.input_index(c));
    tj["cities"] = ids;
    tj["length"] = t.length;
    nlohmann::json path = nlohmann::json::array();
    for (const Point& p : t.path) path.push_back({p.x + o.x, p.y + o.y});
    tj["path"] = path;
    std::vector<Point> goals;
    nlohmann::json goals_json = nlohmann::json::array();
    for (int c : t.cities) {
      goals.push_back(pr.oracle_points()[c]);
      goals_json.push_back({goals.back().x + o.x, goals.back().y + o.y});
    }
    tj["goals"] = goals_json;
    tj["path_goal"] = goal_positions(t.path, goals);
    tours.push_back(tj);
  }
  j["tours"] = tours;
  if (pr.fleet_is_special()) add_fleet(j, pr, s);
  return j;
}

namespace {

// Strict field access for plan_from_json: every accessor names the field (its JSON path) in the
// message, and says what it got, so a hand-edited or truncated plan is easy to fix.
class PlanReader {
 public:
  explicit PlanReader(std::string source) : source_(std::move(source)) {}
  const std::string& source() const { return source_; }

  [[noreturn]] void fail(const std::string& where, const std::string& expected, const nlohmann::json& got) const {
    throw InputError(fmt::format("{}: {} must be {}, got {}", source_, where, expected, json_describe(got)));
  }

  const nlohmann::json& field(const nlohmann::json& obj, const std::string& where, const char* name) const {
    const auto it = obj.find(name);
    if (it == obj.end()) throw InputError(fmt::format("{}: {} is missing", source_, where.empty() ? name : where + "." + name));
    return *it;
  }

  std::string string(const nlohmann::json& j, const std::string& where) const {
    if (!j.is_string()) fail(where, "a string", j);
    return j.get<std::string>();
  }

  double number(const nlohmann::json& j, const std::string& where, const char* expected, double lo) const {
    // The parser refuses NaN and overflowing literals, so every JSON number is finite here.
    if (!j.is_number() || !(j.get<double>() >= lo)) fail(where, expected, j);
    return j.get<double>();
  }

  long long integer(const nlohmann::json& j, const std::string& where, long long lo, long long hi) const {
    const std::string expected = fmt::format("an integer in [{}, {}]", lo, hi);
    if (!j.is_number_integer()) fail(where, expected, j);
    // JSON reads non-negative integers as unsigned: both bounds apply to them too (0 passed as a
    // format_version in [1, 3] before).
    if (j.is_number_unsigned()
            ? j.get<uint64_t>() > static_cast<uint64_t>(hi) || (lo > 0 && j.get<uint64_t>() < static_cast<uint64_t>(lo))
            : j.get<long long>() < lo || j.get<long long>() > hi)
      fail(where, expected, j);
    return j.get<long long>();
  }

  const nlohmann::json& array(const nlohmann::json& j, const std::string& where, const char* expected) const {
    if (!j.is_array()) fail(where, expected, j);
    return j;
  }

  Point point(const nlohmann::json& j, const std::string& where) const {
    if (!j.is_array() || j.size() != 2) fail(where, "[x, y] (2 numbers)", j);
    const double x = number(j[0], where + "[0]", "a number", -INFINITY);
    const double y = number(j[1], where + "[1]", "a number", -INFINITY);
    return {x, y};
  }

 private:
  std::string source_;
};

}  // namespace

namespace {

// format and format_version: absent in version 1 plans (written before the format had a name).
int read_format_version(const PlanReader& rd, const nlohmann::json& j) {
  const auto it = j.find("format_version");
  if (it == j.end()) return 1;
  // JSON reads non-negative integers as unsigned.
  if (it->is_number_unsigned() && it->get<uint64_t>() > static_cast<uint64_t>(kPlanFormatVersion))
    throw InputError(fmt::format("{}: format_version {} is newer than this polymtsp ({}) reads (1 to {})", rd.source(),
                                 it->get<uint64_t>(), kVersion, kPlanFormatVersion));
  const int version = static_cast<int>(rd.integer(*it, "format_version", 1, kPlanFormatVersion));
  const auto& format = rd.field(j, "", "format");
  if (!format.is_string() || format.get<std::string>() != kPlanFormat) {
    // A short string is shown as written: it names the file's real kind.
    const bool show = format.is_string() && format.get<std::string>().size() <= 40;
    throw InputError(fmt::format("{}: format must be \"{}\", got {}", rd.source(), kPlanFormat,
                                 show ? format.dump() : std::string(format.is_string() ? "a long string" : format.type_name())));
  }
  return version;
}

PlanTour read_tour(const PlanReader& rd, const nlohmann::json& tj, const std::string& where) {
  if (!tj.is_object()) rd.fail(where, "an object", tj);
  PlanTour tour;
  const auto& cities = rd.array(rd.field(tj, where, "cities"), where + ".cities", "an array of city positions");
  for (size_t i = 0; i < cities.size(); ++i)
    tour.cities.push_back(
        static_cast<int>(rd.integer(cities[i], fmt::format("{}.cities[{}]", where, i), 0, std::numeric_limits<int>::max())));
  tour.length = rd.number(rd.field(tj, where, "length"), where + ".length", "a number >= 0", 0);
  const auto& path = rd.array(rd.field(tj, where, "path"), where + ".path", "a non-empty array of [x, y] points");
  if (path.empty()) rd.fail(where + ".path", "a non-empty array of [x, y] points", path);
  for (size_t i = 0; i < path.size(); ++i) tour.path.push_back(rd.point(path[i], fmt::format("{}.path[{}]", where, i)));
  return tour;
}

// Version 2 per tour: goals parallel to cities, path_goal parallel to path, every goal flagged
// once, in visiting order, at a path point with exactly its coordinates.
void read_tour_goals(const PlanReader& rd, const nlohmann::json& tj, const std::string& where, PlanTour& tour, int version) {
  const bool open = !tour.end.has_value();
  const size_t n = tour.cities.size();
  const auto& goals = rd.array(rd.field(tj, where, "goals"), where + ".goals", "an array of [x, y] points");
  if (goals.size() != n) rd.fail(where + ".goals", fmt::format("an array of {} points (one per city)", n), goals);
  for (size_t i = 0; i < n; ++i) tour.goals.push_back(rd.point(goals[i], fmt::format("{}.goals[{}]", where, i)));
  const auto& flags = rd.array(rd.field(tj, where, "path_goal"), where + ".path_goal", "an array of integers");
  if (flags.size() != tour.path.size())
    rd.fail(where + ".path_goal", fmt::format("an array of {} integers (one per path point)", tour.path.size()), flags);
  int next = 0;  // the goal the next flag must name
  for (size_t i = 0; i < flags.size(); ++i) {
    const std::string at = fmt::format("{}.path_goal[{}]", where, i);
    const int g = static_cast<int>(rd.integer(flags[i], at, -1, static_cast<long long>(n) - 1));
    tour.path_goal.push_back(g);
    if (g < 0) continue;
    // A closed or fixed-end route starts and ends off its goals; an open one ends at its last.
    if (!open && (i == 0 || i + 1 == flags.size()))
      rd.fail(at,
              version < 3 ? "-1 (the first and last path points are the depot)"
                          : "-1 (the first and last path points are the start and end)",
              flags[i]);
    if (open && i == 0 && flags.size() > 1) rd.fail(at, "-1 (the first path point is the start)", flags[i]);
    if (g != next) rd.fail(at, fmt::format("-1 or {} (goals are flagged once each, in visiting order)", next), flags[i]);
    if (!geometry::same_coordinates(tour.path[i], tour.goals[g]))
      throw InputError(
          fmt::format("{}: {} flags goal {}, but {}.path[{}] is not at {}.goals[{}]", rd.source(), at, g, where, i, where, g));
    ++next;
  }
  if (next != static_cast<int>(n))
    throw InputError(fmt::format("{}: {}.path_goal flags {} of the {} goals", rd.source(), where, next, n));
}

// Version 3 per tour: its robot and where it starts and ends; the path must agree.
void read_tour_fleet(const PlanReader& rd, const nlohmann::json& tj, const std::string& where, size_t index, PlanTour& tour) {
  const auto& robot = rd.field(tj, where, "robot");
  tour.robot = static_cast<int>(index);
  if (robot.is_string())
    tour.robot_name = robot.get<std::string>();
  else if (rd.integer(robot, where + ".robot", 0, std::numeric_limits<int>::max()) != static_cast<long long>(index))
    rd.fail(where + ".robot", fmt::format("a name or {} (the tour's index)", index), robot);
  tour.start = rd.point(rd.field(tj, where, "start"), where + ".start");
  const auto& end = rd.field(tj, where, "end");
  tour.end = end.is_null() ? std::nullopt : std::optional<Point>(rd.point(end, where + ".end"));
  tour.time = rd.number(rd.field(tj, where, "time"), where + ".time", "a number >= 0", 0);
  tour.speed = rd.number(rd.field(tj, where, "speed"), where + ".speed", "a number > 0", std::numeric_limits<double>::min());
  const auto& limit = rd.field(tj, where, "length_limit");
  if (!limit.is_null())
    tour.length_limit = rd.number(limit, where + ".length_limit", "null or a number > 0", std::numeric_limits<double>::min());
  if (!geometry::same_coordinates(tour.path.front(), tour.start))
    throw InputError(fmt::format("{}: {}.path[0] is not at {}.start", rd.source(), where, where));
  if (tour.end && !geometry::same_coordinates(tour.path.back(), *tour.end))
    throw InputError(fmt::format("{}: {}.path ends elsewhere than {}.end", rd.source(), where, where));
}

// Version 2 plan-wide fields: provenance (map, version) and units.
void read_provenance(const PlanReader& rd, const nlohmann::json& j, PlanFile& plan) {
  rd.string(rd.field(j, "", "polymtsp_version"), "polymtsp_version");
  const auto& file = rd.field(j, "", "map_file");
  if (!file.is_null()) plan.map_file = rd.string(file, "map_file");
  const auto& hash = rd.field(j, "", "map_sha256");
  if (!hash.is_null()) {
    if (!hash.is_string() || !text::is_sha256_hex(hash.get<std::string>()))
      rd.fail("map_sha256", "null or 64 lowercase hexadecimal digits", hash);
    plan.map_sha256 = hash.get<std::string>();
  }
  plan.robot_radius = rd.number(rd.field(j, "", "robot_radius"), "robot_radius", "a number >= 0", 0);
  plan.world_unit = rd.string(rd.field(j, "", "world_unit"), "world_unit");
  if (plan.world_unit.empty()) rd.fail("world_unit", "a unit name", rd.field(j, "", "world_unit"));
}

// Whether a recorded value equals its recomputation from the other recorded numbers: JSON keeps
// doubles to the last bit, so only the rounding of one division or max separates them.
bool recorded_equal(double recorded, double recomputed) {
  return std::abs(recorded - recomputed) <= 1e-9 * std::max(1.0, std::abs(recomputed));
}

// The plan-wide figures must follow from the tours (a hand-edited plan must not show a length,
// time or feasibility its tours do not have): L is the longest tour, and from version 3 each
// tour's time is its length over its speed, max_time the longest time, and feasible says whether
// every tour is within its length_limit; total_length, when recorded, is the tours' sum.
void check_totals(const PlanReader& rd, const nlohmann::json& j, const PlanFile& plan) {
  double longest = 0, slowest = 0, sum = 0;
  bool within = true;
  for (size_t t = 0; t < plan.tours.size(); ++t) {
    const PlanTour& tour = plan.tours[t];
    longest = std::max(longest, tour.length);
    sum += tour.length;
    slowest = std::max(slowest, tour.time);
    if (tour.length_limit && over_length_limit(tour.length, *tour.length_limit)) within = false;
    if (plan.format_version >= 3 && !recorded_equal(tour.time, tour.length / tour.speed))
      throw InputError(fmt::format("{}: tours[{}].time {} is not its length {} over its speed {}", rd.source(), t, tour.time,
                                   tour.length, tour.speed));
  }
  if (!recorded_equal(plan.max_length, longest))
    throw InputError(fmt::format("{}: max_length {} is not the longest tour length {}", rd.source(), plan.max_length, longest));
  if (const auto it = j.find("total_length"); it != j.end()) {
    const double total = rd.number(*it, "total_length", "a number >= 0", 0);
    if (!recorded_equal(total, sum))
      throw InputError(fmt::format("{}: total_length {} is not the sum of the tour lengths {}", rd.source(), total, sum));
  }
  if (plan.format_version < 3) return;
  if (!recorded_equal(plan.max_time, slowest))
    throw InputError(fmt::format("{}: max_time {} is not the longest tour time {}", rd.source(), plan.max_time, slowest));
  if (plan.feasible != within)
    throw InputError(fmt::format("{}: feasible is {}, but {}", rd.source(), plan.feasible ? "true" : "false",
                                 within ? "every tour is within its length_limit" : "a tour is over its length_limit"));
}

// The run's description (docs/PLAN_FORMAT.md: problem, seed, cq, lower_bound, time_s, iterations,
// status), which the viewer shows: optional for readers, but of the stated type when present, and
// the lower bound not above the objective it bounds (L; a fleet's max_time).
void read_run_fields(const PlanReader& rd, const nlohmann::json& j, const PlanFile& plan) {
  auto present = [&](const char* key) -> const nlohmann::json* {
    const auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
  };
  for (const char* key : {"problem", "lower_bound_kind", "status"})
    if (const auto* v = present(key)) rd.string(*v, key);
  if (const auto* v = present("seed"); v && !v->is_number_unsigned()) rd.fail("seed", "an integer in [0, 2^64 - 1]", *v);
  if (const auto* v = present("iterations")) rd.integer(*v, "iterations", 0, std::numeric_limits<long long>::max());
  if (const auto* v = present("cq")) rd.number(*v, "cq", "a number >= 0", 0);
  if (const auto* v = present("time_s"); v && !v->is_null()) rd.number(*v, "time_s", "null or a number >= 0", 0);
  if (const auto* v = present("lower_bound")) {
    const double bound = rd.number(*v, "lower_bound", "a number >= 0", 0);
    const double objective = plan.format_version >= 3 ? plan.max_time : plan.max_length;
    if (bound > objective && !recorded_equal(bound, objective))
      throw InputError(fmt::format("{}: lower_bound {} is above the {} {} it bounds", rd.source(), bound,
                                   plan.format_version >= 3 ? "max_time" : "max_length", objective));
  }
}

// Every input city but the depot's in exactly one tour (docs/PLAN_FORMAT.md), when the plan
// records how many there are.
void read_coverage(const PlanReader& rd, const nlohmann::json& j, PlanFile& plan) {
  const auto it = j.find("cities");
  if (it == j.end()) return;
  plan.cities = static_cast<int>(rd.integer(*it, "cities", 1, std::numeric_limits<int>::max()));
  if (const auto d = j.find("depot_input_city"); d != j.end() && !d->is_null())
    plan.depot_input_city = static_cast<int>(rd.integer(*d, "depot_input_city", 0, plan.cities - 1));
  std::vector<int> tour_of(static_cast<size_t>(plan.cities), -1);
  for (size_t t = 0; t < plan.tours.size(); ++t)
    for (size_t i = 0; i < plan.tours[t].cities.size(); ++i) {
      const int c = plan.tours[t].cities[i];
      const std::string at = fmt::format("tours[{}].cities[{}]", t, i);
      if (c >= plan.cities)
        throw InputError(
            fmt::format("{}: {} is {}, but the plan has {} cities (0 to {})", rd.source(), at, c, plan.cities, plan.cities - 1));
      if (plan.depot_input_city == c)
        throw InputError(fmt::format("{}: {} is {}, the depot (depot_input_city), which no tour visits", rd.source(), at, c));
      if (tour_of[c] >= 0)
        throw InputError(fmt::format("{}: {}: city {} is already in tours[{}]", rd.source(), at, c, tour_of[c]));
      tour_of[c] = static_cast<int>(t);
    }
  for (int c = 0; c < plan.cities; ++c)
    if (tour_of[c] < 0 && plan.depot_input_city != c)
      throw InputError(fmt::format("{}: city {} (of cities = {}) is in no tour", rd.source(), c, plan.cities));
}

}  // namespace

PlanFile plan_from_json(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = parse_json_document(text);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", source, e.what()));
  }
  return plan_from_json(j, source);
}

PlanFile plan_from_json(const nlohmann::json& j, const std::string& source) {
  const PlanReader rd(source);
  if (!j.is_object()) rd.fail("the plan", "a JSON object", j);
  PlanFile plan;
  plan.source = source;
  plan.format_version = read_format_version(rd, j);
  plan.solver = rd.string(rd.field(j, "", "solver"), "solver");
  plan.robots = static_cast<int>(rd.integer(rd.field(j, "", "robots"), "robots", 1, std::numeric_limits<int>::max()));
  plan.depot = rd.point(rd.field(j, "", "depot"), "depot");
  plan.max_length = rd.number(rd.field(j, "", "max_length"), "max_length", "a number >= 0", 0);
  // Version 1 writers always wrote scale, but the version 1 reader did not need it.
  if (plan.format_version >= 2 || j.contains("scale")) {
    plan.scale = rd.number(rd.field(j, "", "scale"), "scale", "a number", -INFINITY);
    if (!acceptable_scale(plan.scale)) throw InputError(fmt::format("{}: scale {}", source, scale_rule(plan.scale)));
  }
  if (plan.format_version >= 2) read_provenance(rd, j, plan);
  const auto& tours = rd.array(rd.field(j, "", "tours"), "tours", "an array of tours");
  if (tours.size() != static_cast<size_t>(plan.robots))
    rd.fail("tours", fmt::format("an array of {} tours (robots = {})", plan.robots, plan.robots), tours);
  if (plan.format_version >= 3) {
    plan.max_time = rd.number(rd.field(j, "", "max_time"), "max_time", "a number >= 0", 0);
    const auto& feasible = rd.field(j, "", "feasible");
    if (!feasible.is_boolean()) rd.fail("feasible", "true or false", feasible);
    plan.feasible = feasible.get<bool>();
  }
  for (size_t t = 0; t < tours.size(); ++t) {
    const std::string where = fmt::format("tours[{}]", t);
    PlanTour& tour = plan.tours.emplace_back(read_tour(rd, tours[t], where));
    // Older versions: the paper's fleet (closed at the depot, speed 1).
    tour.robot = static_cast<int>(t);
    tour.start = plan.depot;
    tour.end = plan.depot;
    tour.time = tour.length;
    if (plan.format_version >= 3) read_tour_fleet(rd, tours[t], where, t, tour);
    // Version 2: the paper's closed routes run from the depot back to it (written from the same
    // doubles, so exactly).
    if (plan.format_version == 2 &&
        !(geometry::same_coordinates(tour.path.front(), plan.depot) && geometry::same_coordinates(tour.path.back(), plan.depot)))
      throw InputError(fmt::format("{}: {}.path does not start and end at the depot", rd.source(), where));
    if (plan.format_version >= 2) read_tour_goals(rd, tours[t], where, tour, plan.format_version);
  }
  if (plan.format_version < 3) plan.max_time = plan.max_length;
  check_totals(rd, j, plan);
  read_coverage(rd, j, plan);
  read_run_fields(rd, j, plan);
  return plan;
}

std::optional<std::string> plan_map_mismatch(const PlanFile& plan, const std::string& map_sha256) {
  if (!plan.map_sha256 || *plan.map_sha256 == map_sha256) return std::nullopt;
  return fmt::format("made for {} (SHA-256 {}...)", plan.map_file.value_or("another map"), plan.map_sha256->substr(0, 12));
}

}  // namespace polymtsp::problem
