#pragma once
// Brute-force optimum of the fleet objective (issue 14) for tiny instances: every assignment of
// the goals to the robots and every visiting order, scored by solvers::route_time (the longest
// route time), routes over their robot's max_length excluded. O(n! x C(n+k-1, k-1) x n): meant
// for n <= 8 goals and k <= 3 robots. Shared by the fleet-model and the fleet-solver tests.
#include <algorithm>
#include <limits>
#include <numeric>
#include <vector>

#include "polymtsp/paths/oracle.hpp"
#include "polymtsp/solvers/robot_spec.hpp"

namespace polymtsp::testing {

struct FleetOptimum {
  double max_time = std::numeric_limits<double>::infinity();  ///< infinity: no plan within the limits
  std::vector<std::vector<int>> tours;                        ///< goals (oracle ids) per robot
  bool feasible() const { return max_time < std::numeric_limits<double>::infinity(); }
};

/// The optimum over goals 1..goals of `oracle` (map units; times = length x scale / speed).
inline FleetOptimum brute_force_fleet(const paths::Oracle& oracle, double scale, int goals,
                                      const std::vector<solvers::RobotSpec>& fleet) {
  const int k = static_cast<int>(fleet.size());
  FleetOptimum best;
  std::vector<int> perm(static_cast<size_t>(goals));
  std::iota(perm.begin(), perm.end(), 1);
  // cuts[0] <= cuts[1] <= ... <= cuts[k-2] split perm into k consecutive (possibly empty) routes
  // taken by robots 0..k-1 in order: with every permutation this covers every assignment and order.
  std::vector<int> cuts(static_cast<size_t>(std::max(k - 1, 0)), 0);
  std::vector<std::vector<int>> tours(static_cast<size_t>(k));
  do {
    std::fill(cuts.begin(), cuts.end(), 0);
    for (;;) {
      double worst = 0;
      bool ok = true;
      for (int r = 0; r < k && ok; ++r) {
        const int from = r == 0 ? 0 : cuts[r - 1], to = r == k - 1 ? goals : cuts[r];
        tours[r].assign(perm.begin() + from, perm.begin() + to);
        const double len = solvers::route_length(oracle, fleet[r], tours[r]) * scale;
        if (len > fleet[r].max_length) ok = false;
        worst = std::max(worst, len / fleet[r].speed);
      }
      if (ok && worst < best.max_time) {
        best.max_time = worst;
        best.tours = tours;
      }
      // Next non-decreasing cut vector in [0, goals].
      int i = k - 2;
      while (i >= 0 && cuts[i] == goals) --i;
      if (i < 0) break;
      ++cuts[i];
      for (int j = i + 1; j < k - 1; ++j) cuts[j] = cuts[i];
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

}  // namespace polymtsp::testing
