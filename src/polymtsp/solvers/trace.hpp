#pragma once
// The improvement trace of a run (issue 15, time-to-target curves): each time the solver's best
// solution so far gets better, (seconds on the run's clock, its objective). The objective is the
// one of every solver (robot_spec.hpp): the longest route TIME, length x scale / speed, seconds.
//
// Only solutions within every robot's max_length are recorded: a penalised (over-limit) best of
// GENIUS or HGS is not a plan a user could stop with, so its point is left out, and a target is
// never "reached" by an infeasible plan. Solvers record what they have already computed (their
// own route costs, no extra tour evaluation); finish_trace() then makes the last point the final
// plan's exact value (lengths recomputed in double from the oracle).
#include <cstddef>
#include <vector>

namespace polymtsp::solvers {

struct TracePoint {
  double t = 0;          ///< seconds since the run's clock started (StopCondition::elapsed)
  double objective = 0;  ///< longest route time, seconds (the longest length L for a uniform fleet)
  bool operator==(const TracePoint& o) const { return t == o.t && objective == o.objective; }
};

/// Points in order of time, objective strictly decreasing, at most kMaxPoints of them.
class Trace {
 public:
  /// Memory bound: a 10^5-goal run improves far more often than a curve needs. When full, every
  /// second point between the first and the last is dropped (deterministic: it depends only on
  /// the number of points), so the trace keeps its whole time span at half the resolution. A
  /// dropped point can only make a time-to-target read from the trace later, never earlier.
  static constexpr size_t kMaxPoints = 2048;

  /// Adds (t, objective) when the objective is below the last point's (else ignores it).
  void record(double t, double objective);
  /// Records every point of `later`, a later stage of the same run whose clock started
  /// `offset` seconds after this one's (0: the same clock).
  void append(const Trace& later, double offset = 0);
  const std::vector<TracePoint>& points() const { return points_; }
  bool empty() const { return points_.empty(); }

 private:
  void thin();
  std::vector<TracePoint> points_;
};

/// Relative difference below which a recorded objective is the final plan's value (a solver's
/// float distances or incremental sums against the lengths recomputed in double).
inline constexpr double kTraceTolerance = 1e-6;

/// The trace as a plan reports it. When the final plan is feasible its exact objective
/// `final_objective` (s) becomes the last point: recorded points within kTraceTolerance of it,
/// or below it (a best the solver's float rounding put lower, or that the length-limit repair
/// made longer), are dropped, and the final point takes the time of the earliest dropped point
/// within the tolerance (when the solver found that solution), else `t_end` (s, when the solver
/// returned). An infeasible final plan adds no point: the trace then holds only the feasible
/// solutions the run had on the way (usually none).
std::vector<TracePoint> finish_trace(const Trace& trace, double final_objective, bool feasible, double t_end);

}  // namespace polymtsp::solvers
