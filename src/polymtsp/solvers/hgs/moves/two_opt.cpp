#include <algorithm>

#include "polymtsp/solvers/hgs/moves/moves.hpp"

namespace polymtsp::solvers::hgs {

Lengths evaluate(const Routes& s, const TwoOpt& m) {
  const Instance& ins = s.instance();
  const int a = s.at(m.r, m.i), b = s.at(m.r, m.i + 1), c = s.at(m.r, m.j), e = s.at(m.r, m.j + 1);
  const double len = s.length(m.r) - ins.d(a, b) - ins.d(c, e) + ins.d(a, c) + ins.d(b, e);
  return {len, len};
}

void apply(Routes& s, const TwoOpt& m) {
  std::vector<int> r = s.route(m.r);
  std::reverse(r.begin() + (m.i + 1), r.begin() + (m.j + 1));
  s.set_route(m.r, std::move(r));
}

}  // namespace polymtsp::solvers::hgs
