#pragma once
// The exact min-max Split (Prins 2004 for the sum; here for the longest route): cut a giant tour
// (a permutation of the goals) into consecutive segments, segment r for robot r (robots in
// fleet order, segments may be empty), minimising the largest route cost.
#include <vector>

#include "polymtsp/solvers/hgs/instance.hpp"

namespace polymtsp::solvers::hgs {

class Split {
 public:
  explicit Split(const Instance& ins) : ins_(ins) {}

  /// Routes (goal ids per robot) of an optimal split of `tour` (every goal once).
  ///
  /// Method: let f_r(i, j) be robot r's cost for the segment tour[i..j-1] (start -> goals ->
  /// end). With metric distances f_r is nondecreasing in j and nonincreasing in i (triangle
  /// inequality: a segment never costs less than a sub-segment, the empty one included). The
  /// DP  D_r(j) = min_i max(D_{r-1}(i), f_r(i, j))  (D_0(0) = 0, D_0(j > 0) = inf) is then over
  /// a nondecreasing D_{r-1} and a nonincreasing f_r(., j): the minimum of their maximum is at
  /// their crossing, found by bisection, so D_k(n), the optimal bound T*, costs O(k n log n)
  /// time and O(n) memory (f in O(1) from prefix sums). The routes are recovered by the greedy
  /// test at T*: each robot in turn takes the longest segment with f_r <= T*, which covers the
  /// tour whenever any split with bound T* exists (exchange argument on the cut positions).
  std::vector<std::vector<int>> split(const std::vector<int>& tour);

  /// D_k(n) of the last split(): its longest route cost.
  double bound() const { return bound_; }

  /// f_r(i, j) for the current tour (tests).
  double segment_cost(int r, int i, int j) const;

 private:
  void prepare(const std::vector<int>& tour);
  const Instance& ins_;
  const std::vector<int>* tour_ = nullptr;
  std::vector<double> prefix_;  ///< prefix_[i]: length tour[0] -> ... -> tour[i]
  std::vector<double> prev_, cur_;
  double bound_ = 0;
};

}  // namespace polymtsp::solvers::hgs
