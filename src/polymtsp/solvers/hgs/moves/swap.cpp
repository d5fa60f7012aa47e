#include <utility>

#include "polymtsp/solvers/hgs/moves/moves.hpp"

namespace polymtsp::solvers::hgs {

Lengths evaluate(const Routes& s, const Swap& m) {
  const Instance& ins = s.instance();
  const int u = s.at(m.a, m.i), pu = s.at(m.a, m.i - 1), nu = s.at(m.a, m.i + 1);
  const int v = s.at(m.b, m.j), pv = s.at(m.b, m.j - 1), nv = s.at(m.b, m.j + 1);
  Lengths out;
  out.a = s.length(m.a) - ins.d(pu, u) - ins.d(u, nu) + ins.d(pu, v) + ins.d(v, nu);
  out.b = s.length(m.b) - ins.d(pv, v) - ins.d(v, nv) + ins.d(pv, u) + ins.d(u, nv);
  return out;
}

void apply(Routes& s, const Swap& m) {
  std::vector<int> a = s.route(m.a), b = s.route(m.b);
  std::swap(a[static_cast<size_t>(m.i)], b[static_cast<size_t>(m.j)]);
  s.set_route(m.a, std::move(a));
  s.set_route(m.b, std::move(b));
}

}  // namespace polymtsp::solvers::hgs
