#pragma once
// The local-search operators (one file each). Every operator has a description struct, an O(1)
// evaluation giving the new lengths of the routes it changes (from Routes' positions and prefix
// lengths; distances are symmetric, so a reversed segment keeps its inner length) and an apply
// that rewrites those routes (O(route size); call Routes::finish() after).
#include "polymtsp/solvers/hgs/routes.hpp"

namespace polymtsp::solvers::hgs {

/// New lengths (map units) of the changed routes: `a` and `b` (b == a's for intra-route moves).
struct Lengths {
  double a = 0, b = 0;
};

/// Relocate / inter-route or-opt: the `count` (1..3) goals at positions i..i+count-1 of route a
/// go, reversed or not, after position j (-1: right after the start) of route b != a.
struct Relocate {
  int a, i, count, b, j;
  bool reversed;
};
Lengths evaluate(const Routes& s, const Relocate& m);
void apply(Routes& s, const Relocate& m);

/// Swap: the goal at position i of route a and the goal at position j of route b != a trade places.
struct Swap {
  int a, i, b, j;
};
Lengths evaluate(const Routes& s, const Swap& m);
void apply(Routes& s, const Swap& m);

/// Cross-exchange (Taillard et al. 1997): the `ca` goals at positions i..i+ca-1 of route a and
/// the `cb` goals at positions j..j+cb-1 of route b != a trade places, each keeping its
/// orientation; ca, cb in 1..3 (1 and 1 is Swap).
struct CrossExchange {
  int a, i, ca, b, j, cb;
};
Lengths evaluate(const Routes& s, const CrossExchange& m);
void apply(Routes& s, const CrossExchange& m);

/// 2-opt* (Potvin & Rousseau 1995): route a is cut after position i, route b after position j
/// (-1: after the start) and the tails are exchanged; each route keeps its own start and end.
struct TwoOptStar {
  int a, i, b, j;
};
Lengths evaluate(const Routes& s, const TwoOptStar& m);
void apply(Routes& s, const TwoOptStar& m);

/// Intra-route or-opt: the `count` (1..3) goals at positions i..i+count-1 of route r go,
/// reversed or not, after position j of the same route, j outside [i-1, i+count-1].
struct OrOpt {
  int r, i, count, j;
  bool reversed;
};
Lengths evaluate(const Routes& s, const OrOpt& m);
void apply(Routes& s, const OrOpt& m);

/// Intra-route 2-opt: the goals at positions i+1..j (i < j) of route r are reversed; i = -1
/// starts at the start, and the segment may run to the last goal.
struct TwoOpt {
  int r, i, j;
};
Lengths evaluate(const Routes& s, const TwoOpt& m);
void apply(Routes& s, const TwoOpt& m);

}  // namespace polymtsp::solvers::hgs
