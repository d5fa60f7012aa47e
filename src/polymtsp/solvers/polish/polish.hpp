#pragma once
// Local-search polish of a finished plan (issue 16 item 2), for SOM's tours: the SOM adapts its
// rings on the §4.3/§4.4 approximations, so its tours are not even locally optimal on the exact
// distances (they cross themselves). The polish runs the HGS solver's operators (hgs/moves,
// O(1) deltas, fleet-aware) on the oracle's exact city-city distances:
//   1. every intra-route 2-opt and or-opt (segments of 1-3 goals, either way round) of every
//      route, first improvement, until none improves (each route is then 2-opt and or-opt optimal);
//   2. hgs::LocalSearch: granular relocate, swap, 2-opt* and intra-route moves, then every
//      relocation of the longest route's goals into the other routes; its min-max acceptance (a
//      move lowers the longest route time, or keeps it and lowers the total) moves goals from the
//      longest routes toward the shortest;
//   3. step 1 again on the routes step 2 changed, and steps 2-3 until neither improves.
#include <cstdint>
#include <vector>

#include "polymtsp/paths/oracle.hpp"
#include "polymtsp/solvers/robot_spec.hpp"
#include "polymtsp/solvers/solver.hpp"

namespace polymtsp::solvers::polish {

/// Polishes `tours` (tours[r]: goal ids of robot r, every goal 1..goals exactly once) in place.
/// Never raises the longest route time (exact, from the oracle in double: the search compares
/// float distances, so a polished plan that rounding made longer is dropped for the input) and
/// never makes a plan within every battery limit exceed one. `scale`: world units per map unit.
/// `seed` draws the order in which step 2 scans the goals (same input and seed, same output).
/// Returns false when `stop` expired first: `tours` is then a valid plan, partly polished (or
/// the input). Throws InputError when the distance matrix (4 bytes per pair of oracle ids) is
/// above problem::memory_limit_mb(). Time: O(n^2) per pass of step 1 per route and per granular
/// pass of step 2; the matrix is O(m^2) for m oracle ids.
bool polish(const paths::Oracle& oracle, double scale, int goals, const std::vector<RobotSpec>& fleet, uint64_t seed,
            const StopCondition& stop, std::vector<std::vector<int>>& tours);

}  // namespace polymtsp::solvers::polish
