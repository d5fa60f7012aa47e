#include "polymtsp/solvers/hgs/individual.hpp"

namespace polymtsp::solvers::hgs {

Individual Individual::from(const Routes& s) {
  Individual ind;
  ind.routes = s.all();
  ind.max_cost = s.max_cost();
  ind.total_cost = s.total_cost();
  ind.feasible = s.within_limits();
  const size_t n = static_cast<size_t>(s.instance().goals()) + 1;
  ind.succ.assign(n, 0);
  ind.pred.assign(n, 0);
  for (const auto& r : ind.routes) {
    for (size_t p = 0; p < r.size(); ++p) {
      ind.tour.push_back(r[p]);
      ind.pred[static_cast<size_t>(r[p])] = p == 0 ? 0 : r[p - 1];
      ind.succ[static_cast<size_t>(r[p])] = p + 1 == r.size() ? 0 : r[p + 1];
    }
  }
  return ind;
}

bool lower_costs(double max_a, double total_a, double max_b, double total_b, double eps) {
  if (max_a < max_b - eps) return true;
  if (max_a > max_b + eps) return false;
  return total_a < total_b - eps;
}

bool better(const Individual& a, const Individual& b, double eps) {
  return lower_costs(a.max_cost, a.total_cost, b.max_cost, b.total_cost, eps);
}

double broken_pairs(const Individual& a, const Individual& b) {
  const size_t n = a.succ.size();
  if (n <= 1) return 0;
  int broken = 0;
  for (size_t g = 1; g < n; ++g) {
    if (a.succ[g] != b.succ[g] && a.succ[g] != b.pred[g]) ++broken;
    if (a.pred[g] == 0 && b.pred[g] != 0 && b.succ[g] != 0) ++broken;
  }
  return static_cast<double>(broken) / static_cast<double>(n - 1);
}

}  // namespace polymtsp::solvers::hgs
