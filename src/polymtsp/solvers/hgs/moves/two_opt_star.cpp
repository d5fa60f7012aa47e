#include "polymtsp/solvers/hgs/moves/moves.hpp"

namespace polymtsp::solvers::hgs {

namespace {

// Length of route `head`'s part up to position i followed by route `tail`'s goals after
// position j, ending at `head`'s end.
double joined(const Routes& s, int head, int i, int tail, int j) {
  const Instance& ins = s.instance();
  const int from = s.at(head, i), end = ins.end(head);
  const int n = s.size(tail);
  if (j + 1 >= n) return s.prefix(head, i) + ins.d(from, end);
  const int first = s.at(tail, j + 1), last = s.at(tail, n - 1);
  const double inner = s.prefix(tail, n - 1) - s.prefix(tail, j + 1);
  return s.prefix(head, i) + ins.d(from, first) + inner + ins.d(last, end);
}

}  // namespace

Lengths evaluate(const Routes& s, const TwoOptStar& m) { return {joined(s, m.a, m.i, m.b, m.j), joined(s, m.b, m.j, m.a, m.i)}; }

void apply(Routes& s, const TwoOptStar& m) {
  const std::vector<int>&a = s.route(m.a), &b = s.route(m.b);
  std::vector<int> na(a.begin(), a.begin() + (m.i + 1)), nb(b.begin(), b.begin() + (m.j + 1));
  na.insert(na.end(), b.begin() + (m.j + 1), b.end());
  nb.insert(nb.end(), a.begin() + (m.i + 1), a.end());
  s.set_route(m.a, std::move(na));
  s.set_route(m.b, std::move(nb));
}

}  // namespace polymtsp::solvers::hgs
