#include "polymtsp/export/waypoints.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "polymtsp/geometry/error.hpp"

namespace polymtsp::exporter {

using geometry::Point;

std::optional<WaypointFormat> waypoint_format_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".csv") return WaypointFormat::Csv;
  if (ext == ".yaml" || ext == ".yml") return WaypointFormat::Nav2Yaml;
  if (ext == ".geojson") return WaypointFormat::GeoJson;
  return std::nullopt;
}

const char* waypoint_extensions() { return ".csv, .yaml, .yml or .geojson"; }

const char* kind_name(WaypointKind k) {
  switch (k) {
    case WaypointKind::Start:
      return "start";
    case WaypointKind::Goal:
      return "goal";
    case WaypointKind::Via:
      return "via";
    case WaypointKind::End:
      return "end";
  }
  return "via";
}

namespace {

// Headings along a path (see Waypoint::yaw): toward the next point that differs, else the
// heading of the point before. A robot reaching a waypoint with this yaw faces its next leg, so
// a follower that turns in place at each pose turns toward where it goes next.
std::vector<double> headings(const std::vector<Point>& path) {
  const size_t n = path.size();
  std::vector<size_t> next(n, n);  // next[i]: first j > i with path[j] != path[i], or n
  for (size_t i = n - 1; i-- > 0;) next[i] = geometry::same_coordinates(path[i + 1], path[i]) ? next[i + 1] : i + 1;
  std::vector<double> yaw(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    if (next[i] < n)
      yaw[i] = std::atan2(path[next[i]].y - path[i].y, path[next[i]].x - path[i].x);
    else if (i > 0)
      yaw[i] = yaw[i - 1];
  }
  return yaw;
}

std::vector<Waypoint> tour_waypoints(const problem::PlanTour& t, double scale) {
  const std::vector<double> yaw = headings(t.path);
  std::vector<Waypoint> out;
  double length = 0;  // map units, scaled once per point so the sum is the plan's own
  for (size_t i = 0; i < t.path.size(); ++i) {
    Waypoint w;
    w.p = t.path[i];
    w.yaw = yaw[i];
    if (i > 0) length += std::hypot(t.path[i].x - t.path[i - 1].x, t.path[i].y - t.path[i - 1].y);
    w.length = length * scale;
    // An open route (plan format 3) ends at its last goal: that point is a goal, not an "end".
    if (i == 0)
      w.kind = WaypointKind::Start;
    else if (t.path_goal[i] >= 0) {
      w.kind = WaypointKind::Goal;
      w.order = t.path_goal[i];
      w.city = t.cities[w.order];
    } else if (i + 1 == t.path.size())
      w.kind = WaypointKind::End;
    out.push_back(w);
  }
  return out;
}

// Shortest decimal that reads back as the same double, always with a '.' so YAML 1.1 readers
// (PyYAML, yaml-cpp) take it for a float, not an integer or (for "1e+20") a string.
std::string real(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".ni") != std::string::npos) return s;  // has a point, or inf / nan (never written)
  const size_t e = s.find('e');
  return e == std::string::npos ? s + ".0" : s.insert(e, ".0");
}

std::string csv_text(const std::vector<std::vector<Waypoint>>& robots) {
  std::string out = "robot,seq,x,y,yaw,kind,order,city,length\n";
  for (size_t r = 0; r < robots.size(); ++r)
    for (size_t i = 0; i < robots[r].size(); ++i) {
      const Waypoint& w = robots[r][i];
      const std::string order = w.order >= 0 ? fmt::format("{}", w.order) : "";
      const std::string city = w.city >= 0 ? fmt::format("{}", w.city) : "";
      out += fmt::format("{},{},{},{},{},{},{},{},{}\n", r, i, real(w.p.x), real(w.p.y), real(w.yaw), kind_name(w.kind), order,
                         city, real(w.length));
    }
  return out;
}

// One geometry_msgs/PoseStamped as a ROS 2 message in YAML: header.frame_id, pose.position and
// pose.orientation, the yaw as the unit quaternion (0, 0, sin(yaw/2), cos(yaw/2)).
void emit_pose(YAML::Emitter& y, const Waypoint& w) {
  y << YAML::BeginMap;
  y << YAML::Key << "header" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "frame_id" << YAML::Value << "map"
    << YAML::EndMap;
  y << YAML::Key << "pose" << YAML::Value << YAML::BeginMap;
  y << YAML::Key << "position" << YAML::Value << YAML::Flow << YAML::BeginMap;
  y << YAML::Key << "x" << YAML::Value << real(w.p.x) << YAML::Key << "y" << YAML::Value << real(w.p.y);
  y << YAML::Key << "z" << YAML::Value << real(0.0) << YAML::EndMap;
  y << YAML::Key << "orientation" << YAML::Value << YAML::Flow << YAML::BeginMap;
  y << YAML::Key << "x" << YAML::Value << real(0.0) << YAML::Key << "y" << YAML::Value << real(0.0);
  y << YAML::Key << "z" << YAML::Value << real(std::sin(w.yaw / 2)) << YAML::Key << "w" << YAML::Value
    << real(std::cos(w.yaw / 2)) << YAML::EndMap;
  y << YAML::EndMap << YAML::EndMap;
}

std::string nav2_yaml_text(const problem::PlanFile& plan, const std::vector<std::vector<Waypoint>>& robots) {
  YAML::Emitter y;
  y << YAML::Comment("polymtsp waypoints: per robot, the poses of a nav2 FollowWaypoints goal (docs/PLAN_FORMAT.md)");
  y << YAML::BeginMap;
  y << YAML::Key << "format" << YAML::Value << "polymtsp-waypoints";
  y << YAML::Key << "format_version" << YAML::Value << 1;
  y << YAML::Key << "frame_id" << YAML::Value << "map";
  y << YAML::Key << "world_unit" << YAML::Value << YAML::DoubleQuoted << plan.world_unit;
  y << YAML::Key << "scale" << YAML::Value << real(plan.scale);
  y << YAML::Key << "map_file" << YAML::Value;
  if (plan.map_file)
    y << YAML::DoubleQuoted << *plan.map_file;
  else
    y << YAML::Null;
  y << YAML::Key << "map_sha256" << YAML::Value;
  if (plan.map_sha256)
    y << YAML::DoubleQuoted << *plan.map_sha256;  // 64 hex digits may read as a number unquoted
  else
    y << YAML::Null;
  y << YAML::Key << "robots" << YAML::Value << YAML::BeginSeq;
  for (size_t r = 0; r < robots.size(); ++r) {
    const problem::PlanTour& t = plan.tours[r];
    y << YAML::BeginMap << YAML::Key << "robot" << YAML::Value << r;
    // A fleet's plan (version 3): the robot's name (for its namespace), speed and route time.
    if (!t.robot_name.empty()) y << YAML::Key << "name" << YAML::Value << YAML::DoubleQuoted << t.robot_name;
    y << YAML::Key << "length" << YAML::Value << real(robots[r].back().length);
    if (plan.format_version >= 3) {
      y << YAML::Key << "speed" << YAML::Value << real(t.speed);
      y << YAML::Key << "time" << YAML::Value << real(t.time);
    }
    std::vector<size_t> goals;
    for (size_t i = 0; i < robots[r].size(); ++i)
      if (robots[r][i].kind == WaypointKind::Goal) goals.push_back(i);
    y << YAML::Key << "goal_indices" << YAML::Value << YAML::Flow << goals;
    y << YAML::Key << "poses" << YAML::Value << YAML::BeginSeq;
    for (const Waypoint& w : robots[r]) emit_pose(y, w);
    y << YAML::EndSeq << YAML::EndMap;
  }
  y << YAML::EndSeq << YAML::EndMap;
  if (!y.good()) throw std::logic_error(std::string("nav2 YAML emitter: ") + y.GetLastError());
  return std::string(y.c_str()) + "\n";
}

std::string geojson_text(const problem::PlanFile& plan, const std::vector<std::vector<Waypoint>>& robots) {
  using J = nlohmann::ordered_json;  // "type" first, as GeoJSON is usually read
  J features = J::array();
  for (size_t r = 0; r < robots.size(); ++r) {
    J line = J::array();
    for (const Waypoint& w : robots[r]) line.push_back({w.p.x, w.p.y});
    J props = {{"kind", "route"}, {"robot", r}};
    const problem::PlanTour& t = plan.tours[r];
    if (!t.robot_name.empty()) props["name"] = t.robot_name;  // a fleet's plan: as in the nav2 YAML
    props["length"] = robots[r].back().length;
    if (plan.format_version >= 3) {
      props["speed"] = t.speed;
      props["time"] = t.time;
    }
    features.push_back(
        {{"type", "Feature"}, {"geometry", {{"type", "LineString"}, {"coordinates", line}}}, {"properties", props}});
  }
  for (size_t r = 0; r < robots.size(); ++r)
    for (const Waypoint& w : robots[r])
      if (w.kind == WaypointKind::Goal)
        features.push_back({{"type", "Feature"},
                            {"geometry", {{"type", "Point"}, {"coordinates", {w.p.x, w.p.y}}}},
                            {"properties", {{"kind", "goal"}, {"robot", r}, {"order", w.order}, {"input_index", w.city}}}});
  features.push_back({{"type", "Feature"},
                      {"geometry", {{"type", "Point"}, {"coordinates", {plan.depot.x, plan.depot.y}}}},
                      {"properties", {{"kind", "depot"}}}});
  // "polymtsp" is a foreign member (RFC 7946 section 6.1): the coordinates are map-frame map units, not WGS84.
  const J meta = {{"format_version", 1},
                  {"frame_id", "map"},
                  {"world_unit", plan.world_unit},
                  {"scale", plan.scale},
                  {"map_file", plan.map_file ? J(*plan.map_file) : J(nullptr)},
                  {"map_sha256", plan.map_sha256 ? J(*plan.map_sha256) : J(nullptr)}};
  const J fc = {{"type", "FeatureCollection"}, {"polymtsp", meta}, {"features", features}};
  return fc.dump(1) + "\n";
}

}  // namespace

std::vector<std::vector<Waypoint>> plan_waypoints(const problem::PlanFile& plan) {
  if (plan.format_version < 2)
    throw InputError(fmt::format(
        "{}: a format_version 1 plan does not say which path points are goals; solve again to export waypoints", plan.source));
  std::vector<std::vector<Waypoint>> out;
  for (const problem::PlanTour& t : plan.tours) out.push_back(tour_waypoints(t, plan.scale));
  return out;
}

std::string waypoints_text(const problem::PlanFile& plan, WaypointFormat format) {
  const auto robots = plan_waypoints(plan);
  switch (format) {
    case WaypointFormat::Csv:
      return csv_text(robots);
    case WaypointFormat::Nav2Yaml:
      return nav2_yaml_text(plan, robots);
    case WaypointFormat::GeoJson:
      return geojson_text(plan, robots);
  }
  return {};
}

}  // namespace polymtsp::exporter
