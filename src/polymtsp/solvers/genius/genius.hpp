#pragma once
// GENIUS for the min-max MTSP (paper §4.1): k tours built by GENI, a tabu search moving cities
// between tours (removal by unstringing, insertion by GENI), finished by US post-optimisation.
#include "polymtsp/paths/oracle.hpp"
#include "polymtsp/solvers/robot_spec.hpp"
#include "polymtsp/solvers/solver.hpp"

namespace polymtsp::solvers::genius {

struct GeniusParams {
  int p = 5;            ///< GENI neighbourhood size (fast: 5, quality: 14), >= 1
  int q = 5;            ///< tours considered for a city: its q nearest (by nearest tour vertex), >= 1
  int t_max = 10;       ///< stop after this many tabu iterations without a better longest tour (fast: 10, quality: 100), >= 0
  int tenure_min = 7;   ///< tabu tenure drawn uniformly from [tenure_min, tenure_max] iterations
  int tenure_max = 27;  ///< see tenure_min
  int max_iterations = 1000000;  ///< hard cap on tabu iterations, >= 0
};

inline GeniusParams genius_fast() { return {5, 5, 10, 7, 27, 1000000}; }
inline GeniusParams genius_quality() { return {14, 5, 100, 7, 27, 1000000}; }

/// Matrix nodes GENIUS uses for a fleet: the oracle's cities plus one dummy per robot whose route
/// is not closed (genius.cpp RouteModel); fleet null: the uniform fleet, no dummy.
int matrix_nodes(int cities, const std::vector<RobotSpec>* fleet);

/// Memory GENIUS needs for m oracle cities, in MB: the dense distance matrix (8 bytes per pair)
/// and GENI's neighbour lists (4 bytes per pair); quadratic, 1.1e5 MB for 10^5 cities. solve()
/// refuses (InputError naming the figure) when it exceeds problem::memory_limit_mb().
double memory_mb(int cities);

/// Throws InputError naming the figure when memory_mb(cities) exceeds problem::memory_limit_mb();
/// solve() calls it first, and a hybrid before its first stage so the refusal comes up front.
void check_memory(int cities);

/// Solves the min-max problem over route times (length / speed) with k >= 1 routes, each from
/// its robot's start through its goals to its end (closed, open or fixed; genius.cpp RouteModel).
/// A route over its max_length is not excluded but penalised: its cost is (length + 100 x excess)
/// / speed, so the best plan found is returned even when none is feasible. Throws InputError for
/// bad parameters, k < 1 or k > number of goals (check_robots), a fleet of another size. `scale`:
/// world units per map unit (max_length is in world units, the oracle in map units).
/// Deterministic per seed. With `start` (k goal lists, anchors excluded, every goal once) the
/// tabu search starts from those routes after US on each of them, instead of the GENI
/// construction (hybrid solvers, e.g. SOM then GENIUS).
/// `stop` is a hard budget (issue 15): polled per matrix row, per neighbour list, per construction
/// insertion, per tabu iteration and per candidate city within it, and per US step. Expiring
/// before the lists exist gives `start` or else solvers::sweep_tours; during the construction
/// the remaining goals go in by cheapest plain insertion; later, the best solution so far.
SolveResult solve(const paths::Oracle& oracle, int k, const GeniusParams& params, const StopCondition& stop, uint64_t seed,
                  const std::vector<std::vector<int>>* start = nullptr, const FleetInput& fleet = {}, double scale = 1);

}  // namespace polymtsp::solvers::genius
