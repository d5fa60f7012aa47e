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
  // 2-opt making u and v adjacent, both ways: exchanging the edges after u and v, or the edges
  // before them (with only the first, half of the neighbour-list 2-opt moves were never tried).
  const int lo = std::min(pu, pv), hi = std::max(pu, pv);
  if (try_move(s, r, r, TwoOpt{r, lo, hi})) return true;
  return try_move(s, r, r, TwoOpt{r, lo - 1, hi - 1});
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

// Whether the moves around (u, v) are tried. A full pass skips a pair only when neither route
// changed since u's last full scan (Vidal 2022 §3.4); a local pass also when neither u's nor v's
// neighbourhood changed since u's last scan (Bentley's don't-look bits at goal level), which
// ignores that a move's acceptance depends on the route costs: the full pass after local passes
// converge rescans every pair whose routes changed (the route-level rule; like it, it does not
// rescan a pair whose acceptance changed only through a third route's cost, nor, in local passes,
// the goals inside a reversed segment, whose unordered neighbours are unchanged).
bool LocalSearch::scan_pair(const Routes& s, int u, int v, bool local, long full_last, long local_last) const {
  if (local) return local_last < 0 || s.touched(u) > local_last || s.touched(v) > local_last;
  return full_last < 0 || s.changed(s.route_of(u)) > full_last || s.changed(s.route_of(v)) > full_last;
}

// The moves around u and each of its neighbours that scan_pair selects; stamps u as scanned.
bool LocalSearch::scan_goal(Routes& s, int u, bool local) {
  const size_t i = static_cast<size_t>(u);
  const long full_last = tested_[i], local_last = seen_[i];
  seen_[i] = s.clock();
  if (!local) tested_[i] = s.clock();
  bool improved = false;
  for (int v : ins_.neighbours(u))
    if (scan_pair(s, u, v, local, full_last, local_last)) improved |= moves_around(s, u, v);
  return into_empty_route(s, u) || improved;
}

bool LocalSearch::granular_pass(Routes& s, const StopCondition& stop, bool local, bool& stopped) {
  bool improved = false;
  for (int u : order_) {
    if (stop.expired()) {
      stopped = true;
      return improved;
    }
    improved |= scan_goal(s, u, local);
  }
  return improved;
}

void LocalSearch::queue_touched(Routes& s) {
  auto push = [&](int g) {
    if (queued_[static_cast<size_t>(g)]) return;
    queued_[static_cast<size_t>(g)] = 1;
    work_.push_back(g);
  };
  for (int g : s.touch_log()) {
    push(g);
    for (int u : ins_.listed_by(g)) push(u);
  }
  s.clear_touch_log();
}

bool LocalSearch::descend_locally(Routes& s, const StopCondition& stop) {
  queued_.assign(static_cast<size_t>(ins_.goals()) + 1, 0);
  work_.clear();
  queue_touched(s);
  for (size_t next = 0; next < work_.size(); ++next) {
    if (next % 64 == 0 && stop.expired()) return false;
    const int u = work_[next];
    queued_[static_cast<size_t>(u)] = 0;
    scan_goal(s, u, true);
    queue_touched(s);
  }
  return true;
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
    for (int b = 0; b < s.count() && !moved; ++b)
      if (b != l) moved = relocate_anywhere(s, l, s.pos_of(u), b);
    improved |= moved;
  }
  return improved;
}

// The first accepted Relocate{a, i, 1, b, j, false} over j = -1 .. size(b) - 1, applied. The
// lengths are evaluate(Relocate)'s, term for term (its segment-length term is 0 for one goal, and
// adding 0 changes no sum), with the removal from route a computed once: the focus step spends
// most of its time here (measured: a third of a local search at n = 3000, k = 5).
bool LocalSearch::relocate_anywhere(Routes& s, int a, int i, int b) {
  const int u = s.at(a, i), before = s.at(a, i - 1), after = s.at(a, i + 1);
  Lengths len;
  len.a = s.length(a) - ins_.d(before, u) - ins_.d(u, after) + ins_.d(before, after);
  const std::vector<int>& rb = s.route(b);
  const int nb = s.size(b);
  const double length_b = s.length(b);
  int x = ins_.start(b);
  for (int j = -1; j < nb; ++j) {
    const int y = j + 1 < nb ? rb[static_cast<size_t>(j + 1)] : ins_.end(b);
    len.b = length_b - ins_.d(x, y) + ins_.d(x, u) + ins_.d(u, y);
    if (accepts(s, a, b, len)) {
      apply(s, Relocate{a, i, 1, b, j, false});
      s.finish();
      return true;
    }
    x = y;
  }
  return false;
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

void LocalSearch::mark_seen(Routes& s) {
  if (order_.size() != static_cast<size_t>(ins_.goals())) {
    order_.resize(static_cast<size_t>(ins_.goals()));
    std::iota(order_.begin(), order_.end(), 1);
  }
  seen_.assign(order_.size() + 1, s.clock());
  tested_.assign(order_.size() + 1, s.clock());
  s.clear_touch_log();
}

bool LocalSearch::run(Routes& s, std::mt19937_64& rng, const StopCondition& stop) {
  order_.resize(static_cast<size_t>(ins_.goals()));
  std::iota(order_.begin(), order_.end(), 1);
  std::shuffle(order_.begin(), order_.end(), rng);
  tested_.assign(order_.size() + 1, -1);
  seen_.assign(order_.size() + 1, -1);
  bool stopped = false, local = false;
  while (true) {
    bool improved = granular_pass(s, stop, local, stopped);
    s.clear_touch_log();  // only descend_locally reads it
    if (stopped) return false;
    if (params_.local_passes) {
      // After an improving pass, rescan only where something changed; once that converges, one
      // full pass confirms (or finds more, then local passes again).
      const bool full_next = !improved && local;
      local = improved;
      if (improved || full_next) continue;
    }
    if (!improved && params_.focus && s.count() > 1) improved = focus_on_longest(s, stop, stopped);
    if (!improved && !stopped && params_.focus >= 2) improved = improve_longest_route(s);
    if (stopped) return false;
    if (!improved) return true;
    local = params_.local_passes != 0;
  }
}

}  // namespace polymtsp::solvers::hgs
