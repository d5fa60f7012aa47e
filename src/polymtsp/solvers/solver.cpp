#include "polymtsp/solvers/solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "polymtsp/geometry/error.hpp"

namespace polymtsp::solvers {

void check_robots(int k, int n, std::string_view field) {
  if (n < 1) throw InputError("the problem has no cities besides the depot");
  const std::string f(field);
  if (k < 1) throw InputError(f, fmt::format("must be >= 1, got {}", k));
  if (k > n) throw InputError(f, fmt::format("{} exceeds the number of cities ({})", k, n));
}

const char* status_name(SolveStatus s) {
  switch (s) {
    case SolveStatus::Converged:
      return "converged";
    case SolveStatus::IterationLimit:
      return "iteration_limit";
    case SolveStatus::TimeLimit:
      return "time_limit";
  }
  return "?";
}

namespace {
// Index of cell (x, y) along the Hilbert curve of a 2^16 x 2^16 grid (the classic rotate-and-flip
// walk): nearby indices are nearby cells, so a city order by index has short steps.
uint64_t hilbert_index(uint32_t x, uint32_t y) {
  uint64_t d = 0;
  for (uint32_t s = 1u << 15; s > 0; s >>= 1) {
    const uint32_t rx = (x & s) ? 1 : 0, ry = (y & s) ? 1 : 0;
    d += static_cast<uint64_t>(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {
      if (rx == 1) {
        x = s - 1 - (x & (s - 1));
        y = s - 1 - (y & (s - 1));
      }
      std::swap(x, y);
    }
  }
  return d;
}
}  // namespace

std::vector<std::vector<int>> sweep_tours(const paths::Oracle& o, int k) {
  return sweep_tours(o, o.city_count() - 1, uniform_fleet(k));
}

std::vector<std::vector<int>> sweep_tours(const paths::Oracle& o, int n, const std::vector<RobotSpec>& fleet) {
  const int k = static_cast<int>(fleet.size());
  const geometry::Point d = o.city(0);
  double x0 = d.x, y0 = d.y, x1 = d.x, y1 = d.y;
  for (int c = 1; c <= n; ++c) {
    x0 = std::min(x0, o.city(c).x), y0 = std::min(y0, o.city(c).y);
    x1 = std::max(x1, o.city(c).x), y1 = std::max(y1, o.city(c).y);
  }
  const double span = std::max({x1 - x0, y1 - y0, 1e-300});
  auto cell = [&](double v, double lo) { return static_cast<uint32_t>(std::min(65535.0, (v - lo) / span * 65535.0)); };
  auto angle = [&](int c) { return std::atan2(o.city(c).y - d.y, o.city(c).x - d.x); };
  // Sectors of equal goal count by angle around the depot; inside a sector, Hilbert order.
  std::vector<std::pair<double, int>> by_angle(n);
  for (int c = 1; c <= n; ++c) by_angle[c - 1] = {angle(c), c};
  std::sort(by_angle.begin(), by_angle.end());  // ties by city id: deterministic
  std::vector<std::vector<std::pair<uint64_t, int>>> sectors(k);
  for (int i = 0; i < n; ++i) {
    const int c = by_angle[i].second;
    sectors[static_cast<size_t>(i) * k / n].emplace_back(hilbert_index(cell(o.city(c).x, x0), cell(o.city(c).y, y0)), c);
  }
  // Robots by the angle of their start (at the depot: angle 0 and their index order).
  std::vector<int> robots(k);
  for (int r = 0; r < k; ++r) robots[r] = r;
  auto start_angle = [&](int r) { return fleet[r].start == 0 ? 0.0 : angle(fleet[r].start); };
  std::stable_sort(robots.begin(), robots.end(), [&](int a, int b) { return start_angle(a) < start_angle(b); });
  std::vector<std::vector<int>> tours(k);
  for (int i = 0; i < k; ++i) {
    std::sort(sectors[i].begin(), sectors[i].end());
    for (const auto& [key, c] : sectors[i]) tours[robots[i]].push_back(c);
  }
  return tours;
}

namespace {
// Plain insertion of goal v into route `goals` of robot `rs`: the cheapest position and the new
// route length (map units).
std::pair<size_t, double> cheapest_insertion(const paths::Oracle& o, const RobotSpec& rs, const std::vector<int>& goals, int v) {
  const double base = route_length(o, rs, goals);
  const size_t m = goals.size();
  size_t best_at = 0;
  double best = INFINITY;
  // Position i: v before goals[i] (i = m: after the last goal).
  for (size_t i = 0; i <= m; ++i) {
    const int prev = i == 0 ? rs.start : goals[i - 1];
    const int next = i < m ? goals[i] : (rs.open() ? -1 : rs.end);
    const double add = o.city_distance(prev, v) + (next >= 0 ? o.city_distance(v, next) - o.city_distance(prev, next) : 0.0);
    if (add < best) {
      best = add;
      best_at = i;
    }
  }
  return {best_at, base + best};
}

// One repair move (see repair_length_limits); false when none exists.
bool repair_step(const paths::Oracle& o, double scale, const std::vector<RobotSpec>& fleet,
                 std::vector<std::vector<int>>& tours) {
  const int k = static_cast<int>(fleet.size());
  int worst = -1;
  double worst_rel = 0;
  for (int r = 0; r < k; ++r) {
    const double rel = route_length(o, fleet[r], tours[r]) * scale / fleet[r].max_length;
    if (rel > 1 && rel > worst_rel) worst = r, worst_rel = rel;
  }
  if (worst < 0) return false;
  // Goals of the worst route by decreasing saving of their removal.
  std::vector<std::pair<double, size_t>> savings;
  const double len = route_length(o, fleet[worst], tours[worst]);
  for (size_t i = 0; i < tours[worst].size(); ++i) {
    std::vector<int> without = tours[worst];
    without.erase(without.begin() + static_cast<long>(i));
    savings.emplace_back(route_length(o, fleet[worst], without) - len, i);
  }
  std::sort(savings.begin(), savings.end());
  for (const auto& [saving, i] : savings) {
    const int v = tours[worst][i];
    int to = -1;
    size_t to_at = 0;
    double to_time = INFINITY;
    for (int r = 0; r < k; ++r) {
      if (r == worst) continue;
      const auto [at, l] = cheapest_insertion(o, fleet[r], tours[r], v);
      if (l * scale > fleet[r].max_length || l / fleet[r].speed >= to_time) continue;
      to = r, to_at = at, to_time = l / fleet[r].speed;
    }
    if (to < 0) continue;
    tours[worst].erase(tours[worst].begin() + static_cast<long>(i));
    tours[to].insert(tours[to].begin() + static_cast<long>(to_at), v);
    return true;
  }
  return false;
}
}  // namespace

void repair_length_limits(const paths::Oracle& o, double scale, const std::vector<RobotSpec>& fleet,
                          std::vector<std::vector<int>>& tours) {
  // Each move puts a goal into a route that stays within its limit; a goal can come back only
  // after the receiver went over, which these moves never cause, so n moves per route bound it.
  size_t goals = 0;
  for (const auto& t : tours) goals += t.size();
  for (size_t moves = 0; moves <= goals * fleet.size() && repair_step(o, scale, fleet, tours); ++moves) {
  }
}

}  // namespace polymtsp::solvers
