#include <algorithm>

#include "polymtsp/solvers/hgs/moves/moves.hpp"

namespace polymtsp::solvers::hgs {

namespace {

// New length of route r when its goals at positions i..i+c-1 are replaced by route `other`'s
// goals at positions j..j+e-1 (same orientation).
double replaced(const Routes& s, int r, int i, int c, int other, int j, int e) {
  const Instance& ins = s.instance();
  const int before = s.at(r, i - 1), after = s.at(r, i + c);
  const double old_inner = s.prefix(r, i + c - 1) - s.prefix(r, i);
  const double new_inner = s.prefix(other, j + e - 1) - s.prefix(other, j);
  return s.length(r) - ins.d(before, s.at(r, i)) - old_inner - ins.d(s.at(r, i + c - 1), after) + ins.d(before, s.at(other, j)) +
         new_inner + ins.d(s.at(other, j + e - 1), after);
}

}  // namespace

Lengths evaluate(const Routes& s, const CrossExchange& m) {
  return {replaced(s, m.a, m.i, m.ca, m.b, m.j, m.cb), replaced(s, m.b, m.j, m.cb, m.a, m.i, m.ca)};
}

void apply(Routes& s, const CrossExchange& m) {
  std::vector<int> a = s.route(m.a), b = s.route(m.b);
  const std::vector<int> sa(a.begin() + m.i, a.begin() + m.i + m.ca), sb(b.begin() + m.j, b.begin() + m.j + m.cb);
  a.erase(a.begin() + m.i, a.begin() + m.i + m.ca);
  a.insert(a.begin() + m.i, sb.begin(), sb.end());
  b.erase(b.begin() + m.j, b.begin() + m.j + m.cb);
  b.insert(b.begin() + m.j, sa.begin(), sa.end());
  s.set_route(m.a, std::move(a));
  s.set_route(m.b, std::move(b));
}

}  // namespace polymtsp::solvers::hgs
