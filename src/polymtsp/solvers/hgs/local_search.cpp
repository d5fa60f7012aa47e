#include "polymtsp/solvers/hgs/local_search.hpp"

#include <algorithm>
#include <numeric>

namespace polymtsp::solvers::hgs {

bool LocalSearch::accepts(const Routes& s, int a, int b, const Lengths& len) const {
  const double eps = ins_.eps();
  if (a == b) return ins_.cost(a, len.a) < s.cost(a) - eps;
  const double na = ins_.cost(a, len.a), nb = ins_.cost(b, len.b);
  const double old_max = params_.pair_acceptance ? std::max(s.cost(a), s.cost(b)) : s.max_cost();
  const double new_max = params_.pair_acceptance ? std::max(na, nb) : std::max({s.max_cost_except(a, b), na, nb});
  if (new_max < old_max - eps) return true;
  if (new_max > old_max + eps) return false;
  return na + nb < s.cost(a) + s.cost(b) - eps;
}

template <class Move>
bool LocalSearch::try_move(Routes& s, int a, int b, const Move& m) {
  if (!accepts(s, a, b, evaluate(s, m))) return false;
  apply(s, m);
  s.finish();
  return true;
}

bool LocalSearch::same_route_moves(Routes& s, int u, int v) {
  const int r = s.route_of(u), pu = s.pos_of(u), pv = s.pos_of(v), n = s.size(r);
  // Or-opt: the segment starting at u goes after v or before v, either way round.
  for (int c = 1; c <= 3 && pu + c <= n; ++c)
    for (int j : {pv, pv - 1})
      if (j < pu - 1 || j > pu + c - 1)
        for (bool rev : {false, true}) {
          if (c == 1 && rev) continue;
          if (try_move(s, r, r, OrOpt{r, pu, c, j, rev})) return true;
        }
  // 2-opt making u and v adjacent.
  if (pu < pv) return try_move(s, r, r, TwoOpt{r, pu, pv});
  return try_move(s, r, r, TwoOpt{r, pv, pu});
}

bool LocalSearch::other_route_moves(Routes& s, int u, int v) {
  const int a = s.route_of(u), pu = s.pos_of(u), b = s.route_of(v), pv = s.pos_of(v);
  for (int c = 1; c <= 3 && pu + c <= s.size(a); ++c)
    for (int j : {pv, pv - 1})
      for (bool rev : {false, true}) {
        if (c == 1 && rev) continue;
        if (try_move(s, a, b, Relocate{a, pu, c, b, j, rev})) return true;
      }
  if (try_move(s, a, b, Swap{a, pu, b, pv})) return true;
  // Cross-exchange putting u's segment right after v (b's segment after v goes to u's place).
  if (params_.cross_exchange)
    for (int ca = 1; ca <= 3 && pu + ca <= s.size(a); ++ca)
      for (int cb = 1; cb <= 3 && pv + 1 + cb <= s.size(b); ++cb)
        if ((ca > 1 || cb > 1) && try_move(s, a, b, CrossExchange{a, pu, ca, b, pv + 1, cb})) return true;
  if (try_move(s, a, b, TwoOptStar{a, pu, b, pv - 1})) return true;
  return try_move(s, a, b, TwoOptStar{a, pu - 1, b, pv});
}

bool LocalSearch::moves_around(Routes& s, int u, int v) {
  return s.route_of(u) == s.route_of(v) ? same_route_moves(s, u, v) : other_route_moves(s, u, v);
}

bool LocalSearch::into_empty_route(Routes& s, int u) {
  const int e = s.empty_route(), a = s.route_of(u);
  if (e < 0 || e == a) return false;
  return try_move(s, a, e, Relocate{a, s.pos_of(u), 1, e, -1, false});
}

bool LocalSearch::granular_pass(Routes& s, const StopCondition& stop, bool& stopped) {
  bool improved = false;
  for (int u : order_) {
    if (stop.expired()) {
      stopped = true;
      return improved;
    }
    const long last = tested_[static_cast<size_t>(u)];
    tested_[static_cast<size_t>(u)] = s.clock();
    for (int v : ins_.neighbours(u))
      if (last < 0 || s.changed(s.route_of(u)) > last || s.changed(s.route_of(v)) > last) improved |= moves_around(s, u, v);
    improved |= into_empty_route(s, u);
  }
  return improved;
}

// Focus on the longest route: its goals are tried at every position of every other route, not
// only next to their neighbours, because only moves out of that route lower the objective.
bool LocalSearch::focus_on_longest(Routes& s, const StopCondition& stop, bool& stopped) {
  bool improved = false;
  const int l = s.longest();
  const std::vector<int> goals = s.route(l);
  for (int u : goals) {
    if (stop.expired()) {
      stopped = true;
      return improved;
    }
    if (s.longest() != l) return improved;
    bool moved = false;
    for (int b = 0; b < s.count() && !moved; ++b) {
      if (b == l) continue;
      for (int j = -1; j < s.size(b) && !moved; ++j) moved = try_move(s, l, b, Relocate{l, s.pos_of(u), 1, b, j, false});
    }
    improved |= moved;
  }
  return improved;
}

// Every 2-opt and or-opt of the longest route (not only between neighbours): O(size^2) moves on
// the one route whose length is the objective.
bool LocalSearch::improve_longest_route(Routes& s) {
  const int l = s.longest(), n = s.size(l);
  for (int i = -1; i < n - 1; ++i)
    for (int j = i + 1; j < n; ++j)
      if (try_move(s, l, l, TwoOpt{l, i, j})) return true;
  for (int c = 1; c <= 3; ++c)
    for (int i = 0; i + c <= n; ++i)
      for (int j = -1; j < n; ++j) {
        if (j >= i - 1 && j <= i + c - 1) continue;
        if (try_move(s, l, l, OrOpt{l, i, c, j, false})) return true;
        if (c > 1 && try_move(s, l, l, OrOpt{l, i, c, j, true})) return true;
      }
  return false;
}

bool LocalSearch::run(Routes& s, std::mt19937_64& rng, const StopCondition& stop) {
  order_.resize(static_cast<size_t>(ins_.goals()));
  std::iota(order_.begin(), order_.end(), 1);
  std::shuffle(order_.begin(), order_.end(), rng);
  tested_.assign(order_.size() + 1, -1);
  bool stopped = false;
  while (true) {
    bool improved = granular_pass(s, stop, stopped);
    if (stopped) return false;
    if (!improved && params_.focus && s.count() > 1) improved = focus_on_longest(s, stop, stopped);
    if (!improved && !stopped && params_.focus >= 2) improved = improve_longest_route(s);
    if (stopped) return false;
    if (!improved) return true;
  }
}

}  // namespace polymtsp::solvers::hgs
