#pragma once
// Granular local search (Vidal 2022 §3.3-3.4): for each goal u and each goal v of u's neighbour
// list, the moves that put u next to v (relocate and inter-route or-opt, swap, 2-opt*, intra-route
// or-opt and 2-opt), first improvement, until no move improves; then the focus step on the
// longest route. Acceptance is min-max aware and lexicographic: a move is taken when it lowers
// the longest route cost over all routes, or keeps it and lowers the total cost (so the longest
// route never grows; routes off the critical one are shortened for the tie-break).
#include <cstdint>
#include <random>

#include "polymtsp/solvers/hgs/moves/moves.hpp"
#include "polymtsp/solvers/hgs/params.hpp"
#include "polymtsp/solvers/solver.hpp"

namespace polymtsp::solvers::hgs {

class LocalSearch {
 public:
  LocalSearch(const Instance& ins, const HgsParams& params) : ins_(ins), params_(params) {}

  /// Improves `s` to a local optimum; false when `stop` expired first (s is then valid, partly
  /// improved). Goals are scanned in an order drawn from `rng`.
  bool run(Routes& s, std::mt19937_64& rng, const StopCondition& stop);

  /// The repair after a kick: the local rule (scan_pair) applied to a work list of the goals
  /// stamped after the last mark_seen(s) and the goals listing them as neighbours, refilled from
  /// each applied move's stamps, until it is empty (no confirming full pass, no focus): the cost
  /// follows the size of the change, not n. False when `stop` expired.
  bool descend_locally(Routes& s, const StopCondition& stop);
  /// Makes every goal of `s` count as scanned now (before a kick).
  void mark_seen(Routes& s);

  /// The acceptance rule for a move changing routes a and b (a == b: one route) to `len`.
  bool accepts(const Routes& s, int a, int b, const Lengths& len) const;

 private:
  bool granular_pass(Routes& s, const StopCondition& stop, bool local, bool& stopped);
  bool scan_goal(Routes& s, int u, bool local);
  void queue_touched(Routes& s);
  bool scan_pair(const Routes& s, int u, int v, bool local, long full_last, long local_last) const;
  bool moves_around(Routes& s, int u, int v);
  bool same_route_moves(Routes& s, int u, int v);
  bool other_route_moves(Routes& s, int u, int v);
  bool into_empty_route(Routes& s, int u);
  bool focus_on_longest(Routes& s, const StopCondition& stop, bool& stopped);
  bool relocate_anywhere(Routes& s, int a, int i, int b);
  bool improve_longest_route(Routes& s);
  template <class Move>
  bool try_move(Routes& s, int a, int b, const Move& m);

  const Instance& ins_;
  const HgsParams& params_;
  std::vector<int> order_;
  std::vector<long> tested_;  ///< Routes::clock() when each goal was last scanned in a full pass (-1: never)
  std::vector<int> work_;     ///< descend_locally's work list
  std::vector<char> queued_;  ///< goals on it
  std::vector<long> seen_;    ///< Routes::clock() when each goal was last scanned in any pass (-1: never)
};

}  // namespace polymtsp::solvers::hgs
