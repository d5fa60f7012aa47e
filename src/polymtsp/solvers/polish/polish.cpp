#include "polymtsp/solvers/polish/polish.hpp"

#include <algorithm>
#include <random>

#include "polymtsp/solvers/hgs/local_search.hpp"
#include "polymtsp/solvers/hgs/params.hpp"

namespace polymtsp::solvers::polish {

namespace {

using hgs::LocalSearch;
using hgs::Routes;

// Applies the intra-route move `m` of route r when the search's acceptance takes it.
template <class Move>
bool take(const LocalSearch& ls, Routes& s, int r, const Move& m) {
  if (!ls.accepts(s, r, r, hgs::evaluate(s, m))) return false;
  hgs::apply(s, m);
  s.finish();
  return true;
}

// One sweep over every 2-opt of route r: goals i+1..j reversed, i = -1 from the start (LocalSearch's
// granular pass only makes two goals adjacent, so it never reverses a prefix). An improving move is
// applied at once and the sweep goes on. The clock is polled per row.
bool two_opt_sweep(const LocalSearch& ls, Routes& s, int r, const StopCondition& stop, bool& stopped) {
  bool improved = false;
  for (int i = -1; i + 2 < s.size(r); ++i) {
    if (stop.expired()) {
      stopped = true;
      return improved;
    }
    for (int j = i + 2; j < s.size(r); ++j) improved |= take(ls, s, r, hgs::TwoOpt{r, i, j});
  }
  return improved;
}

// One sweep over every or-opt of route r: 1-3 consecutive goals, either way round, to any other
// place of the route.
bool or_opt_sweep(const LocalSearch& ls, Routes& s, int r, const StopCondition& stop, bool& stopped) {
  bool improved = false;
  const int n = s.size(r);  // intra-route moves keep the size
  for (int c = 1; c <= 3; ++c)
    for (int i = 0; i + c <= n; ++i) {
      if (stop.expired()) {
        stopped = true;
        return improved;
      }
      for (int j = -1; j < n; ++j) {
        if (j >= i - 1 && j <= i + c - 1) continue;  // the segment's own place
        improved |= take(ls, s, r, hgs::OrOpt{r, i, c, j, false});
        if (c > 1) improved |= take(ls, s, r, hgs::OrOpt{r, i, c, j, true});
      }
    }
  return improved;
}

// Step 1 (and 3) of the header: the routes changed after clock value `since` (-1: all) until no
// 2-opt and no or-opt improves them; the last two sweeps of each route then found nothing.
void descend_routes(const LocalSearch& ls, Routes& s, long since, const StopCondition& stop, bool& stopped) {
  for (int r = 0; r < s.count() && !stopped; ++r) {
    if (s.changed(r) <= since) continue;
    bool improved = true;
    while (improved && !stopped) {
      improved = two_opt_sweep(ls, s, r, stop, stopped);
      if (!stopped) improved |= or_opt_sweep(ls, s, r, stop, stopped);
    }
  }
}

// Steps 1-3 of the header; false when the clock stopped them.
bool descend(LocalSearch& ls, Routes& s, uint64_t seed, const StopCondition& stop) {
  std::mt19937_64 rng(seed);
  bool stopped = false;
  long since = -1;
  while (true) {
    descend_routes(ls, s, since, stop, stopped);
    if (stopped) return false;
    since = s.clock();
    if (!ls.run(s, rng, stop)) return false;
    if (s.clock() == since) return true;  // the local search moved nothing: every route is settled
  }
}

double max_time(const paths::Oracle& oracle, double scale, const std::vector<RobotSpec>& fleet,
                const std::vector<std::vector<int>>& tours) {
  double m = 0;
  for (size_t r = 0; r < fleet.size(); ++r) m = std::max(m, route_time(oracle, scale, fleet[r], tours[r]));
  return m;
}

bool within_limits(const paths::Oracle& oracle, double scale, const std::vector<RobotSpec>& fleet,
                   const std::vector<std::vector<int>>& tours) {
  for (size_t r = 0; r < fleet.size(); ++r)
    if (route_length(oracle, fleet[r], tours[r]) * scale > fleet[r].max_length) return false;
  return true;
}

// True when `polished` is to replace `input`: within the limits if the input was, and (equally
// feasible) not longer, both measured exactly.
bool better_or_equal(const paths::Oracle& oracle, double scale, const std::vector<RobotSpec>& fleet,
                     const std::vector<std::vector<int>>& input, const std::vector<std::vector<int>>& polished) {
  const bool was_ok = within_limits(oracle, scale, fleet, input), now_ok = within_limits(oracle, scale, fleet, polished);
  if (was_ok != now_ok) return now_ok;
  return max_time(oracle, scale, fleet, polished) <= max_time(oracle, scale, fleet, input);
}

}  // namespace

bool polish(const paths::Oracle& oracle, double scale, int goals, const std::vector<RobotSpec>& fleet, uint64_t seed,
            const StopCondition& stop, std::vector<std::vector<int>>& tours) {
  const int ids = oracle.city_count() + 1;
  hgs::Instance::check_memory(ids, "the polish (parameter polish)");
  // The HGS defaults: neighbour lists, battery-limit penalty, focus on the longest route.
  const hgs::HgsParams hp;
  const std::optional<hgs::Instance> ins = hgs::Instance::build(oracle, scale, goals, fleet, hp.granularity, hp.penalty, stop);
  if (!ins) return false;
  Routes s(*ins, tours);
  LocalSearch ls(*ins, hp);
  const bool complete = descend(ls, s, seed, stop);
  if (better_or_equal(oracle, scale, fleet, tours, s.all())) tours = s.all();
  return complete;
}

}  // namespace polymtsp::solvers::polish
