#pragma once
// One member of the population: its giant tour (the chromosome: routes concatenated in robot
// order), its routes, its cost and the successor/predecessor of each goal (for the broken-pairs
// distance).
#include <vector>

#include "polymtsp/solvers/hgs/routes.hpp"

namespace polymtsp::solvers::hgs {

struct Individual {
  std::vector<int> tour;
  std::vector<std::vector<int>> routes;
  double max_cost = 0;          ///< longest route cost (time + penalty), s
  double total_cost = 0;        ///< sum of route costs, s
  bool feasible = true;         ///< every route within its battery limit (max_cost is then a time)
  std::vector<int> succ, pred;  ///< per goal id; 0 marks a route end (start or end terminal)

  /// The individual of a local-search result.
  static Individual from(const Routes& s);
};

/// Lexicographic: (max_a, total_a) ranks before (max_b, total_b): a smaller longest route cost, or
/// the same (within eps) and a smaller total.
bool lower_costs(double max_a, double total_a, double max_b, double total_b, double eps);
/// lower_costs of a's and b's costs.
bool better(const Individual& a, const Individual& b, double eps);

/// Broken-pairs distance (Prins 2009; Vidal 2012 §4.2): the fraction of goals whose successor in
/// a is neither their successor nor their predecessor in b (route ends count as neighbours), in [0, 1].
double broken_pairs(const Individual& a, const Individual& b);

}  // namespace polymtsp::solvers::hgs
