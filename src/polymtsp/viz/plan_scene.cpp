#include "polymtsp/viz/plan_scene.hpp"

#include <fmt/format.h>

namespace polymtsp::viz {

Scene problem_scene(const problem::Problem& pr) {
  Scene sc;
  if (pr.environment()) sc.domain = &pr.environment()->domain();
  sc.cities = pr.input_cities();
  sc.depot = pr.depot();
  return sc;
}

Scene plan_scene(const problem::Problem& pr, const problem::Solution& s, const std::string& title) {
  Scene sc = problem_scene(pr);
  sc.title = title;
  for (size_t i = 0; i < s.tours.size(); ++i) {
    sc.tours.push_back(s.tours[i].path);
    auto& goals = sc.tour_goals.emplace_back();
    for (int c : s.tours[i].cities) goals.push_back(pr.oracle_points()[c]);
    // Named as messages name it (problem::Problem::robot_label), so a named fleet reads alike in
    // pictures, errors and the viewer.
    sc.tour_labels.push_back(
        fmt::format("{}: {:.2f} ({} cities)", pr.robot_label(static_cast<int>(i)), s.tours[i].length, s.tours[i].cities.size()));
  }
  if (pr.fleet_is_special() && pr.fleet().size() == s.tours.size()) {
    for (const solvers::RobotSpec& r : pr.fleet()) {
      sc.robot_starts.push_back(pr.oracle_points()[r.start]);
      sc.robot_ends.push_back(r.open() || r.closed() ? std::nullopt : std::optional<geometry::Point>(pr.oracle_points()[r.end]));
    }
  }
  sc.legend = {fmt::format("L = {:.3f}", s.max_length()), fmt::format("CE = {:.3f}", s.total_length()),
               fmt::format("CQ = {:.3f}", s.cq())};
  if (!sc.robot_starts.empty()) sc.legend.push_back(fmt::format("longest time = {:.3f} s", s.max_time()));
  return sc;
}

}  // namespace polymtsp::viz
