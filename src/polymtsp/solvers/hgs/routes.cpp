#include "polymtsp/solvers/hgs/routes.hpp"

#include <algorithm>

namespace polymtsp::solvers::hgs {

double route_length(const Instance& ins, int r, const std::vector<int>& goals) {
  int prev = ins.start(r);
  double len = 0;
  for (int g : goals) len += ins.d(prev, g), prev = g;
  return len + ins.d(prev, ins.end(r));
}

Routes::Routes(const Instance& ins, std::vector<std::vector<int>> routes)
    : ins_(&ins), routes_(std::move(routes)), prefix_(routes_.size()), length_(routes_.size()), cost_(routes_.size()) {
  changed_.assign(routes_.size(), 0);
  route_of_.assign(static_cast<size_t>(ins.goals()) + 1, -1);
  pos_of_.assign(static_cast<size_t>(ins.goals()) + 1, -1);
  pred_.assign(static_cast<size_t>(ins.goals()) + 1, -1);
  succ_.assign(static_cast<size_t>(ins.goals()) + 1, -1);
  touched_.assign(static_cast<size_t>(ins.goals()) + 1, 0);
  for (int r = 0; r < count(); ++r) refresh(r);
  finish();
}

// Before refresh(r): stamps each goal of route r whose route or neighbours differ from the last
// refresh, and the 3 goals before it. Neighbours compare as an unordered pair: a 2-opt reverses
// its segment without changing the inner goals' neighbourhoods.
void Routes::mark_touched(int r) {
  const std::vector<int>& g = routes_[static_cast<size_t>(r)];
  const int n = size(r);
  for (int p = 0; p < n; ++p) {
    const size_t u = static_cast<size_t>(g[static_cast<size_t>(p)]);
    const int a = at(r, p - 1), b = at(r, p + 1);
    const bool same = route_of_[u] == r && ((pred_[u] == a && succ_[u] == b) || (pred_[u] == b && succ_[u] == a));
    if (same) continue;
    for (int q = std::max(0, p - 3); q <= p; ++q) {
      touched_[static_cast<size_t>(g[static_cast<size_t>(q)])] = clock_;
      touch_log_.push_back(g[static_cast<size_t>(q)]);
    }
  }
}

void Routes::refresh(int r) {
  const std::vector<int>& g = routes_[static_cast<size_t>(r)];
  std::vector<double>& pre = prefix_[static_cast<size_t>(r)];
  pre.resize(g.size());
  int prev = ins_->start(r);
  double len = 0;
  for (size_t p = 0; p < g.size(); ++p) {
    len += ins_->d(prev, g[p]);
    pre[p] = len;
    prev = g[p];
    route_of_[static_cast<size_t>(g[p])] = r;
    pos_of_[static_cast<size_t>(g[p])] = static_cast<int>(p);
    pred_[static_cast<size_t>(g[p])] = p == 0 ? ins_->start(r) : g[p - 1];
    succ_[static_cast<size_t>(g[p])] = p + 1 == g.size() ? ins_->end(r) : g[p + 1];
  }
  len += ins_->d(prev, ins_->end(r));
  length_[static_cast<size_t>(r)] = len;
  cost_[static_cast<size_t>(r)] = ins_->cost(r, len);
}

bool Routes::within_limits() const {
  for (int r = 0; r < count(); ++r)
    if (!ins_->within_limit(r, length(r))) return false;
  return true;
}

void Routes::set_route(int r, std::vector<int> goals) {
  routes_[static_cast<size_t>(r)] = std::move(goals);
  changed_[static_cast<size_t>(r)] = ++clock_;
  mark_touched(r);
  refresh(r);
}

void Routes::finish() {
  top_ = {-1, -1, -1};
  total_ = 0;
  for (int r = 0; r < count(); ++r) {
    const double c = cost(r);
    total_ += c;
    int p = 3;
    while (p > 0 && (top_[static_cast<size_t>(p - 1)] < 0 || cost(top_[static_cast<size_t>(p - 1)]) < c)) --p;
    if (p < 3) {
      for (int q = 2; q > p; --q) top_[static_cast<size_t>(q)] = top_[static_cast<size_t>(q - 1)];
      top_[static_cast<size_t>(p)] = r;
    }
  }
}

double Routes::max_cost_except(int a, int b) const {
  for (int t : top_)
    if (t >= 0 && t != a && t != b) return cost(t);
  return 0;
}

int Routes::empty_route() const {
  for (int r = 0; r < count(); ++r)
    if (routes_[static_cast<size_t>(r)].empty()) return r;
  return -1;
}

}  // namespace polymtsp::solvers::hgs
