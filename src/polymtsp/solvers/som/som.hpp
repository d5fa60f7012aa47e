#pragma once
// SOM for the min-max MTSP (paper §4.2, Algorithm 1) in the polygonal domain (§5), after Somhom
// et al. [16]: k rings of nodes, winner selection biased towards shorter rings (eq. 6), adaptation
// along collision-free paths (eq. 7), inhibition of winners within an epoch.
#include <functional>

#include "polymtsp/paths/oracle.hpp"
#include "polymtsp/solvers/solver.hpp"

namespace polymtsp::solvers::som {

/// How the ring length l_v of eq. (6) is determined.
enum class RingLength {
  NodeNode,  ///< SOM-nm: sum of node-node path lengths along the ring (§4.4)
  CityTour,  ///< SOM-cc: length of the city tour the ring represents (§5)
};

/// When ring lengths are recomputed. The paper leaves it open; both variants use the same rule.
/// Measured on the Euclidean set (docs/RESULTS-som.md): refreshing once per epoch lets the rings'
/// weights lag a whole epoch behind and the min-max balance fails (mtsp51, k = 3: L 207-283 vs
/// best known 159.6); refreshing the winner's ring after each adaptation gives 167-172.
enum class RingRefresh {
  PerEpoch,         ///< all rings once at the start of every epoch
  PerPresentation,  ///< the winner's ring after every adaptation (default), all rings at epoch start
};

struct SomParams {
  RingLength ring_length = RingLength::CityTour;       ///< variant: som-cc (CityTour) or som-nm (NodeNode)
  RingRefresh refresh = RingRefresh::PerPresentation;  ///< ring-length refresh schedule
  double nodes_per_city = 2.5;                         ///< m = ceil(nodes_per_city * n / k) nodes per ring (paper: 2.5), > 0
  double mu = 0.6;                                     ///< learning rate mu of eq. (7), in (0, 1]
  double alpha = 0.1;                                  ///< gain decreasing rate: G <- (1 - alpha) G per epoch, in (0, 1)
  double gain_a = 0.06;                                ///< G0 = gain_a + gain_b * n (paper: 0.06 + 12.41 n)
  double gain_b = 12.41;                               ///< see gain_a
  double neighbourhood = 0.2;                          ///< f(G, d) = 0 for d >= neighbourhood * m (paper: 0.2), in (0, 0.5)
  double delta = 0.001;                                ///< stop when the epoch error < delta (world units; paper: 0.001)
  int max_epochs = 180;                                ///< epoch limit (paper: 180), >= 1
  double init_radius = 0.01;                           ///< initial ring radius around the depot, fraction of the map diagonal
  /// Beyond the paper (issue 16): after learning, 2-opt and or-opt every tour and move goals off
  /// the longest route on the exact distances (solvers/polish/polish.hpp), within the run's time
  /// limit. Off by default, so som-cc and som-nm stay the paper's. Applied by solve_in_context
  /// (som_solver.hpp: the registry rows), not by solve() below.
  bool polish = false;
};

/// Per-epoch observer for pictures (--frames): epoch number, node positions per ring, G, error.
using EpochObserver =
    std::function<void(int epoch, const std::vector<std::vector<paths::Node>>& rings, double gain, double error)>;

/// Runs Algorithm 1 for k >= 1 robots over the goals 1..n of `fleet` (default: every city but the
/// depot, oracle city 0, and the uniform fleet). Each ring is anchored at its robot's start; a
/// route that is not closed is a chain (open end: free; fixed end: a second anchor); eq. (6)
/// weighs rings by route time (som.cpp, Network). Length limits are not part of the learning:
/// the final tours are repaired by repair_length_limits (solver.hpp), and returned as they are if
/// the repair finds no feasible plan. `scale` converts map units to world units for delta, the
/// reported error and max_length. Throws InputError for k < 1, no goals, a fleet of another size,
/// or parameters outside their limits.
SolveResult solve(const paths::Oracle& oracle, int k, double scale, double map_diagonal, const SomParams& params,
                  const StopCondition& stop, uint64_t seed, const EpochObserver& observer = {}, const FleetInput& fleet = {});

}  // namespace polymtsp::solvers::som
