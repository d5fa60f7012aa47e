#include "polymtsp/solvers/hgs/instance.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/problem/problem.hpp"
#include "polymtsp/solvers/hgs/fallback.hpp"

namespace polymtsp::solvers::hgs {

double Instance::memory_mb(int ids) {
  const double pairs = static_cast<double>(ids) * ids;
  return pairs * sizeof(float) / (1024.0 * 1024.0);
}

void Instance::check_memory(int ids, std::string_view user) {
  const double need = memory_mb(ids), limit = problem::memory_limit_mb();
  if (need > limit)
    // ids = the cities (depot, goals, fleet terminals) + the open end's id.
    throw InputError(fmt::format(
        "problem too large for {}: its distance matrix needs about {} MB ({} x {} x 4 bytes: {} cities and the open end), {}",
        user, problem::format_megabytes(need), ids, ids, ids - 1, problem::over_memory_limit(limit)));
}

namespace {

// slot[id]: the matrix row of each of the `ids` ids. The depot first, the goals in Hilbert order
// (nearby goals in nearby rows), then the robot terminals and the open end in id order.
std::vector<int> matrix_layout(const paths::Oracle& oracle, int goals, int ids) {
  std::vector<int> slot(static_cast<size_t>(ids));
  std::iota(slot.begin(), slot.end(), 0);
  const std::vector<int> order = hilbert_order(oracle, goals);
  for (size_t i = 0; i < order.size(); ++i) slot[static_cast<size_t>(order[i])] = static_cast<int>(i) + 1;
  return slot;
}

}  // namespace

std::optional<Instance> Instance::build(const paths::Oracle& oracle, double scale, int goals, std::vector<RobotSpec> fleet,
                                        int granularity, double penalty, const StopCondition& stop) {
  Instance ins;
  ins.goals_ = goals;
  ins.scale_ = scale;
  ins.penalty_ = penalty;
  ins.fleet_ = std::move(fleet);
  for (const RobotSpec& r : ins.fleet_) {
    ins.time_per_length_.push_back(scale / r.speed);
    ins.limit_.push_back(r.max_length / scale);
  }
  const int m = oracle.city_count();
  ins.ids_ = m + 1;
  check_memory(ins.ids_, "HGS");
  const size_t w = static_cast<size_t>(ins.ids_);
  ins.slot_ = matrix_layout(oracle, goals, ins.ids_);
  ins.dist_.assign(w * w, 0.0f);
  double longest = 0;
  for (int a = 0; a < m; ++a) {
    if (stop.expired()) return std::nullopt;
    const size_t sa = static_cast<size_t>(ins.slot_[static_cast<size_t>(a)]);
    for (int b = a + 1; b < m; ++b) {
      const double dab = oracle.city_distance(a, b);
      longest = std::max(longest, dab);
      const size_t sb = static_cast<size_t>(ins.slot_[static_cast<size_t>(b)]);
      ins.dist_[sa * w + sb] = ins.dist_[sb * w + sa] = static_cast<float>(dab);
    }
  }
  double fastest = 0;
  for (const RobotSpec& r : ins.fleet_) fastest = std::max(fastest, r.speed);
  // A change below eps is noise. Relative to the FASTEST robot's times: a tolerance from the
  // slowest would swallow every move of the fast robots (reviewed: speeds 1e-7 and 1000 froze the
  // search at its seed). problem::kMaxSpeedRatio (1e3) keeps the rounding of the slowest robot's double sums (~1e-16 n x 1e3)
  // below it. Relative to the longest distance only, without an absolute floor: a floor of 1 map
  // unit made eps 1e-3 of the routes on a map 1e-6 units across, and the search cycled on moves
  // within it (an mtsp51 scaled by 1e-8 never finished). 0 when every city coincides: then
  // every cost is exactly 0 and nothing is an improvement.
  ins.eps_ = 1e-9 * longest * scale / fastest;

  // Granular neighbour lists (Toth & Vigo 2003; Vidal 2022 §3.3): the nearest goals only.
  const int g = std::min(granularity, goals - 1);
  ins.neighbours_.assign(static_cast<size_t>(goals) + 1, {});
  std::vector<int> others(static_cast<size_t>(std::max(goals - 1, 0)));
  for (int u = 1; u <= goals; ++u) {
    if (stop.expired()) return std::nullopt;
    others.clear();
    for (int v = 1; v <= goals; ++v)
      if (v != u) others.push_back(v);
    auto closer = [&](int a, int b) { return ins.d(u, a) < ins.d(u, b) || (ins.d(u, a) == ins.d(u, b) && a < b); };
    if (g > 0) {
      std::nth_element(others.begin(), others.begin() + (g - 1), others.end(), closer);
      std::sort(others.begin(), others.begin() + g, closer);
    }
    ins.neighbours_[static_cast<size_t>(u)].assign(others.begin(), others.begin() + std::max(g, 0));
  }
  ins.listed_by_.assign(static_cast<size_t>(goals) + 1, {});
  for (int u = 1; u <= goals; ++u)
    for (int v : ins.neighbours_[static_cast<size_t>(u)]) ins.listed_by_[static_cast<size_t>(v)].push_back(u);
  return ins;
}

}  // namespace polymtsp::solvers::hgs
