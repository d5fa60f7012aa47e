#include "polymtsp/solvers/trace.hpp"

#include <cmath>

namespace polymtsp::solvers {

void Trace::record(double t, double objective) {
  if (!points_.empty() && !(objective < points_.back().objective)) return;
  if (points_.size() >= kMaxPoints) thin();
  points_.push_back({t, objective});
}

void Trace::append(const Trace& later, double offset) {
  for (const TracePoint& p : later.points_) record(p.t + offset, p.objective);
}

void Trace::thin() {
  // Keep indices 0, 2, 4, ... and the last point.
  std::vector<TracePoint> kept;
  kept.reserve(points_.size() / 2 + 2);
  for (size_t i = 0; i + 1 < points_.size(); i += 2) kept.push_back(points_[i]);
  kept.push_back(points_.back());
  points_.swap(kept);
}

std::vector<TracePoint> finish_trace(const Trace& trace, double final_objective, bool feasible, double t_end) {
  std::vector<TracePoint> out = trace.points();
  if (!feasible) return out;
  const double tol = kTraceTolerance * std::abs(final_objective);
  double t = t_end;
  while (!out.empty() && out.back().objective <= final_objective + tol) {
    if (out.back().objective >= final_objective - tol) t = out.back().t;
    out.pop_back();
  }
  out.push_back({t, final_objective});
  return out;
}

}  // namespace polymtsp::solvers
