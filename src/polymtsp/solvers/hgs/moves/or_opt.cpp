#include <algorithm>

#include "polymtsp/solvers/hgs/moves/moves.hpp"

namespace polymtsp::solvers::hgs {

Lengths evaluate(const Routes& s, const OrOpt& m) {
  const Instance& ins = s.instance();
  const int first = s.at(m.r, m.i), last = s.at(m.r, m.i + m.count - 1);
  const int before = s.at(m.r, m.i - 1), after = s.at(m.r, m.i + m.count);
  // j lies outside the segment and not just before it, so the edge (x, y) survives the removal.
  const int x = s.at(m.r, m.j), y = s.at(m.r, m.j + 1);
  const int head = m.reversed ? last : first, tail = m.reversed ? first : last;
  const double len = s.length(m.r) - ins.d(before, first) - ins.d(last, after) + ins.d(before, after) - ins.d(x, y) +
                     ins.d(x, head) + ins.d(tail, y);
  return {len, len};
}

void apply(Routes& s, const OrOpt& m) {
  std::vector<int> r = s.route(m.r);
  std::vector<int> seg(r.begin() + m.i, r.begin() + m.i + m.count);
  if (m.reversed) std::reverse(seg.begin(), seg.end());
  r.erase(r.begin() + m.i, r.begin() + m.i + m.count);
  const int at = m.j < m.i ? m.j + 1 : m.j + 1 - m.count;  // position after the removal
  r.insert(r.begin() + at, seg.begin(), seg.end());
  s.set_route(m.r, std::move(r));
}

}  // namespace polymtsp::solvers::hgs
