#include "polymtsp/bench/time_to_target.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace polymtsp::bench {

namespace {

struct Reference {
  double value = INFINITY;
  bool best_known = false;
};

// Per (problem, k): the best-known value of its first run that has one, else the smallest
// objective of any trace point of its runs (infinity when there is none).
std::map<std::pair<std::string, int>, Reference> references(const std::vector<TraceRun>& runs) {
  std::map<std::pair<std::string, int>, Reference> ref;
  for (const auto& r : runs) {
    Reference& x = ref[{r.problem, r.k}];
    if (x.best_known) continue;
    if (r.best_known) {
      x = {*r.best_known, true};
      continue;
    }
    for (const auto& p : r.trace) x.value = std::min(x.value, p.objective);
  }
  return ref;
}

// The first time the trace is at or below `target` (traces decrease, so the first such point).
std::optional<double> first_time(const std::vector<solvers::TracePoint>& trace, double target) {
  for (const auto& p : trace)
    if (p.objective <= target) return p.t;
  return std::nullopt;
}

}  // namespace

std::vector<TargetTime> time_to_target(const std::vector<TraceRun>& runs, const std::vector<double>& percents) {
  const auto ref = references(runs);
  std::vector<TargetTime> rows;
  for (const auto& r : runs) {
    const Reference& x = ref.at({r.problem, r.k});
    if (!std::isfinite(x.value)) continue;
    for (double pct : percents) {
      TargetTime t;
      t.problem = r.problem;
      t.solver = r.solver;
      t.k = r.k;
      t.trial = r.trial;
      t.percent = pct;
      t.reference = x.value;
      t.best_known = x.best_known;
      t.target = x.value * (1 + pct / 100);
      t.time = first_time(r.trace, t.target);
      rows.push_back(std::move(t));
    }
  }
  return rows;
}

std::vector<TargetEcdf> target_ecdfs(const std::vector<TargetTime>& rows, double percent) {
  std::vector<TargetEcdf> out;
  for (const auto& r : rows) {
    if (r.percent != percent) continue;
    auto it = std::find_if(out.begin(), out.end(), [&](const TargetEcdf& e) { return e.solver == r.solver; });
    if (it == out.end()) {
      out.push_back({r.solver, {}, 0});
      it = out.end() - 1;
    }
    ++it->runs;
    if (r.time) it->times.push_back(*r.time);
  }
  for (auto& e : out) std::sort(e.times.begin(), e.times.end());
  return out;
}

std::string time_to_target_csv(const std::vector<TargetTime>& rows) {
  std::string csv = "problem,k,solver,target_pct,reference,reference_kind,target,trial,time_s\n";
  for (const auto& r : rows)
    csv += fmt::format("{},{},{},{:g},{:.10g},{},{:.10g},{},{}\n", r.problem, r.k, r.solver, r.percent, r.reference,
                       r.best_known ? "best_known" : "best_run", r.target, r.trial, r.time ? fmt::format("{:.6f}", *r.time) : "");
  return csv;
}

}  // namespace polymtsp::bench
