#include "polymtsp/solvers/robot_spec.hpp"

namespace polymtsp::solvers {

std::vector<RobotSpec> uniform_fleet(int k) { return std::vector<RobotSpec>(static_cast<size_t>(k)); }

bool is_uniform(const std::vector<RobotSpec>& fleet) {
  for (const RobotSpec& r : fleet)
    if (r.start != 0 || r.end != 0 || r.speed != 1 || r.max_length != std::numeric_limits<double>::infinity()) return false;
  return true;
}

double route_length(const paths::Oracle& oracle, const RobotSpec& r, const std::vector<int>& goals) {
  if (goals.empty()) return r.open() ? 0.0 : oracle.city_distance(r.start, r.end);
  double len = oracle.city_distance(r.start, goals.front());
  for (size_t i = 1; i < goals.size(); ++i) len += oracle.city_distance(goals[i - 1], goals[i]);
  if (!r.open()) len += oracle.city_distance(goals.back(), r.end);
  return len;
}

double route_time(const paths::Oracle& oracle, double scale, const RobotSpec& r, const std::vector<int>& goals) {
  return route_length(oracle, r, goals) * scale / r.speed;
}

}  // namespace polymtsp::solvers
