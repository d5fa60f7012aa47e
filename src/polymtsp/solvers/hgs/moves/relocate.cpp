#include <algorithm>

#include "polymtsp/solvers/hgs/moves/moves.hpp"

namespace polymtsp::solvers::hgs {

Lengths evaluate(const Routes& s, const Relocate& m) {
  const Instance& ins = s.instance();
  const int first = s.at(m.a, m.i), last = s.at(m.a, m.i + m.count - 1);
  const int before = s.at(m.a, m.i - 1), after = s.at(m.a, m.i + m.count);
  const double inner = s.prefix(m.a, m.i + m.count - 1) - s.prefix(m.a, m.i);
  const int x = s.at(m.b, m.j), y = s.at(m.b, m.j + 1);
  const int head = m.reversed ? last : first, tail = m.reversed ? first : last;
  Lengths out;
  out.a = s.length(m.a) - ins.d(before, first) - inner - ins.d(last, after) + ins.d(before, after);
  out.b = s.length(m.b) - ins.d(x, y) + ins.d(x, head) + inner + ins.d(tail, y);
  return out;
}

void apply(Routes& s, const Relocate& m) {
  std::vector<int> a = s.route(m.a), b = s.route(m.b);
  std::vector<int> seg(a.begin() + m.i, a.begin() + m.i + m.count);
  if (m.reversed) std::reverse(seg.begin(), seg.end());
  a.erase(a.begin() + m.i, a.begin() + m.i + m.count);
  b.insert(b.begin() + (m.j + 1), seg.begin(), seg.end());
  s.set_route(m.a, std::move(a));
  s.set_route(m.b, std::move(b));
}

}  // namespace polymtsp::solvers::hgs
