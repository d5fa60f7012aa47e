#pragma once
// Time-to-target (issue 15 item 5): for each problem and k, a reference objective (the
// best-known value the run lines carry, else the best any run of that problem and k reached) and
// targets a few percent above it; per run, the first time its improvement trace
// (solvers/trace.hpp) is at or below a target. bench-report writes the per-run times as CSV and
// their empirical distribution per solver as a chart (docs/BENCH.md, "Time to target").
#include <optional>
#include <string>
#include <vector>

#include "polymtsp/solvers/trace.hpp"

namespace polymtsp::bench {

/// One recorded run with a trace.
struct TraceRun {
  std::string problem, solver;
  int k = 0, trial = 0;
  std::optional<double> best_known;  ///< the literature's L for the problem and k (set S), if known
  std::vector<solvers::TracePoint> trace;
};

/// Targets above the reference, percent (1 %: within 1 % of best-known).
inline const std::vector<double> kTargetPercents = {1, 2, 5};

/// When one run first reached one target.
struct TargetTime {
  std::string problem, solver;
  int k = 0, trial = 0;
  double percent = 0;          ///< the target is reference x (1 + percent / 100)
  double reference = 0;        ///< best-known value, or the best objective of any run (s)
  bool best_known = false;     ///< reference is the best-known value
  double target = 0;           ///< objective to reach (s)
  std::optional<double> time;  ///< first trace time with objective <= target (s); none: never
};

/// One row per run of `runs` and percent of `percents`, in the order of the runs, then the
/// percents. A (problem, k) whose runs carry no best-known value and hold no trace point at all
/// has no reference and gives no rows.
std::vector<TargetTime> time_to_target(const std::vector<TraceRun>& runs, const std::vector<double>& percents);

/// The empirical distribution of one solver's times for one target percent: `times` sorted (the
/// runs that reached it), `runs` all its runs; the fraction reached by time t is
/// (number of times <= t) / runs.
struct TargetEcdf {
  std::string solver;
  std::vector<double> times;
  int runs = 0;
};

/// Per solver (in order of first appearance in `rows`), the distribution for `percent`.
std::vector<TargetEcdf> target_ecdfs(const std::vector<TargetTime>& rows, double percent);

/// CSV with header problem,k,solver,target_pct,reference,reference_kind,target,trial,time_s (time_s
/// empty when never reached; reference_kind best_known or best_run).
std::string time_to_target_csv(const std::vector<TargetTime>& rows);

}  // namespace polymtsp::bench
