#pragma once
// The one entry shape every solver shares: solve(problem, k, params, stop, seed) -> tours.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string_view>
#include <vector>

#include "polymtsp/paths/oracle.hpp"
#include "polymtsp/solvers/robot_spec.hpp"
#include "polymtsp/solvers/trace.hpp"

namespace polymtsp::solvers {

enum class SolveStatus {
  Converged,       ///< the solver's own stopping rule was met (SOM: error < delta)
  IterationLimit,  ///< ran out of epochs/iterations
  TimeLimit,       ///< stopped by the wall-clock limit; the best complete result so far is returned
};

const char* status_name(SolveStatus s);

/// Wall-clock budget. Solvers poll expired() between iterations. `cancel` (optional, owned by
/// the caller) ends the run early from another thread, as if the budget were spent: a host that
/// cannot wait (Python's Ctrl-C) sets it, and the solver returns its best result so far.
class StopCondition {
 public:
  explicit StopCondition(double seconds = std::numeric_limits<double>::infinity(), const std::atomic<bool>* cancel = nullptr)
      : start_(std::chrono::steady_clock::now()), limit_(seconds), cancel_(cancel) {}
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  bool expired() const { return (cancel_ && cancel_->load(std::memory_order_relaxed)) || elapsed() >= limit_; }
  /// The budget, s (infinity: none); lets an anytime solver plan its phases.
  double limit() const { return limit_; }
  /// A stop condition for one phase of a run: from now, `share` (in [0, 1]) of the time that is
  /// left, and the same cancel flag. Without a limit the phase has none either (so a run with an
  /// iteration budget stays deterministic).
  StopCondition share_of_rest(double share) const {
    return StopCondition(std::isinf(limit_) ? limit_ : share * std::max(0.0, limit_ - elapsed()), cancel_);
  }

 private:
  std::chrono::steady_clock::time_point start_;
  double limit_;
  const std::atomic<bool>* cancel_;
};

struct SolveResult {
  std::vector<std::vector<int>> tours;  ///< oracle city ids per robot, depot (0) excluded
  SolveStatus status = SolveStatus::Converged;
  int iterations = 0;      ///< SOM: learning epochs
  double final_error = 0;  ///< SOM: last epoch's error (world units)
  /// GENIUS: largest route cost of the constructed start: route length / speed, map units per
  /// speed unit, plus the length-limit penalty (genius.cpp); uniform fleet: the longest tour.
  double start_objective = 0;
  /// Best-so-far improvements on the run's clock (trace.hpp): hgs every new best individual,
  /// GENIUS its construction (or start) and each tabu improvement, the hybrid both stages; SOM
  /// none (the plan's final point is its one point).
  Trace trace;
};

/// The fleet of a run as the solvers' own entry points take it (issue 14; robot_spec.hpp):
/// goals are oracle ids 1..goals (-1: every city but the depot); fleet: one RobotSpec per robot
/// (null: uniform_fleet(k), today's fleet).
struct FleetInput {
  int goals = -1;
  const std::vector<RobotSpec>* fleet = nullptr;
};

/// The one check of a robot count k against a problem with n cities to visit (the depot
/// excluded): n >= 1 and 1 <= k <= n (every robot visits at least one city). Throws InputError;
/// `field` names k in the message: library callers "robots", the CLI its flag "--robots", a
/// suite "k". Every solver calls it first; callers that want the refusal before preprocessing
/// ends or before a run starts (the CLI, the bench runner) call it as soon as n is known.
void check_robots(int k, int n, std::string_view field = "robots");

/// Fallback tours when the time limit expires before a solver has any complete result (SOM before
/// its first epoch ends, GENIUS before its neighbour lists exist): the goals 1..goals by angle
/// around the depot (oracle city 0), cut into k sectors of equal goal count, each visited in
/// Hilbert-curve order (short steps, so also cheap to draw). Sector i goes to the i-th robot in
/// the order of the angle of its start around the depot (stable: robots at the depot keep their
/// order, so the uniform fleet gets sector r as before fleets existed). O(n log n), deterministic;
/// a valid plan, not an optimised one (the status says time_limit; length limits are not looked
/// at). Requires 1 <= k <= goals (check_robots), k = fleet.size().
std::vector<std::vector<int>> sweep_tours(const paths::Oracle& oracle, int goals, const std::vector<RobotSpec>& fleet);
/// sweep_tours for the uniform fleet of k robots and every city but the depot as a goal.
std::vector<std::vector<int>> sweep_tours(const paths::Oracle& oracle, int k);

/// Greedy repair of length limits (issue 14), for solvers without a limit in their objective
/// (SOM): while some route is longer than its max_length, the goal of the most over-limit route
/// (relative excess) whose plain removal shortens it most moves to its cheapest plain insertion
/// in another route that stays within its own limit (the move with the smallest resulting route
/// time of the receiver wins; ties by route index). Stops when every route is within its limit or
/// no such move exists (the plan then stays infeasible and is returned as it is). A no-op
/// without limits. Deterministic; O(n^2) per moved goal. tours[r]: goal ids of robot r; scale:
/// world units per map unit (max_length is in world units, the oracle in map units).
void repair_length_limits(const paths::Oracle& oracle, double scale, const std::vector<RobotSpec>& fleet,
                          std::vector<std::vector<int>>& tours);

}  // namespace polymtsp::solvers
