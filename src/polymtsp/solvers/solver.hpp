#pragma once
// The one entry shape every solver shares: solve(problem, k, params, stop, seed) -> tours.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <string_view>
#include <vector>

#include "polymtsp/paths/oracle.hpp"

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

 private:
  std::chrono::steady_clock::time_point start_;
  double limit_;
  const std::atomic<bool>* cancel_;
};

struct SolveResult {
  std::vector<std::vector<int>> tours;  ///< oracle city ids per robot, depot (0) excluded
  SolveStatus status = SolveStatus::Converged;
  int iterations = 0;          ///< SOM: learning epochs
  double final_error = 0;      ///< SOM: last epoch's error (world units)
  double start_objective = 0;  ///< GENIUS: longest tour of the constructed start (map units)
};

/// The one check of a robot count k against a problem with n cities to visit (the depot
/// excluded): n >= 1 and 1 <= k <= n (every robot visits at least one city). Throws InputError;
/// `field` names k in the message: library callers "robots", the CLI its flag "--robots", a
/// suite "k". Every solver calls it first; callers that want the refusal before preprocessing
/// ends or before a run starts (the CLI, the bench runner) call it as soon as n is known.
void check_robots(int k, int n, std::string_view field = "robots");

/// Fallback tours when the time limit expires before a solver has any complete result (SOM before
/// its first epoch ends, GENIUS before its neighbour lists exist): the cities by angle around the
/// depot (oracle city 0), cut into k sectors of equal city count, each visited in Hilbert-curve
/// order (short steps, so also cheap to draw). O(n log n), deterministic; a
/// valid plan, not an optimised one (the status says time_limit). Requires 1 <= k <= n (check_robots).
std::vector<std::vector<int>> sweep_tours(const paths::Oracle& oracle, int k);

}  // namespace polymtsp::solvers
