#pragma once
// A solution under local search: one route of goal ids per robot with the data that makes a
// move's evaluation O(1): each goal's route and position, the length from the route's start to
// each position (prefix sums), each route's length and cost, and the three costliest routes (the
// longest route time over all routes but two, for min-max acceptance).
#include <array>
#include <vector>

#include "polymtsp/solvers/hgs/instance.hpp"

namespace polymtsp::solvers::hgs {

class Routes {
 public:
  Routes(const Instance& ins, std::vector<std::vector<int>> routes);

  const Instance& instance() const { return *ins_; }
  int count() const { return static_cast<int>(routes_.size()); }
  const std::vector<int>& route(int r) const { return routes_[static_cast<size_t>(r)]; }
  const std::vector<std::vector<int>>& all() const { return routes_; }
  int size(int r) const { return static_cast<int>(routes_[static_cast<size_t>(r)].size()); }
  int route_of(int g) const { return route_of_[static_cast<size_t>(g)]; }
  int pos_of(int g) const { return pos_of_[static_cast<size_t>(g)]; }

  /// The id at position p of route r: p = -1 is the start, p = size(r) the end (open_end() for
  /// an open route), else a goal.
  int at(int r, int p) const {
    if (p < 0) return ins_->start(r);
    if (p >= size(r)) return ins_->end(r);
    return routes_[static_cast<size_t>(r)][static_cast<size_t>(p)];
  }
  /// Length from the start to position p (p = -1: 0; p = size(r): the route length).
  double prefix(int r, int p) const {
    if (p < 0) return 0;
    if (p >= size(r)) return length(r);
    return prefix_[static_cast<size_t>(r)][static_cast<size_t>(p)];
  }
  double length(int r) const { return length_[static_cast<size_t>(r)]; }
  double cost(int r) const { return cost_[static_cast<size_t>(r)]; }
  /// max over routes of cost (the objective) and the sum of costs (the tie-break).
  double max_cost() const { return cost(top_[0]); }
  double total_cost() const { return total_; }
  /// The costliest route other than a and b (-1 when there is none).
  double max_cost_except(int a, int b) const;
  int longest() const { return top_[0]; }
  /// Every route within its robot's battery limit (O(k)); max_cost() is then the longest route time.
  bool within_limits() const;
  /// A route without goals, or -1.
  int empty_route() const;

  /// A counter raised by every set_route, and its value at route r's last change: a goal whose
  /// routes did not change since it was last scanned need not be scanned again (Vidal 2022 §3.4).
  long clock() const { return clock_; }
  long changed(int r) const { return changed_[static_cast<size_t>(r)]; }
  /// clock() when goal g's neighbourhood last changed: its route, its predecessor or successor,
  /// or those of one of the 3 goals after it (the segments a move starting at g takes along).
  /// Finer than changed(): with few long routes every route changes in every pass.
  long touched(int g) const { return touched_[static_cast<size_t>(g)]; }
  /// Every goal stamped since the last clear_touch_log(), in stamping order (with repeats).
  const std::vector<int>& touch_log() const { return touch_log_; }
  void clear_touch_log() { touch_log_.clear(); }

  /// Replaces route r's goals and refreshes its data (O(size)); call finish() after the last.
  void set_route(int r, std::vector<int> goals);
  /// Refreshes the three costliest routes and the total (O(k)).
  void finish();

 private:
  void refresh(int r);
  void mark_touched(int r);
  const Instance* ins_;
  std::vector<std::vector<int>> routes_;
  std::vector<std::vector<double>> prefix_;
  std::vector<double> length_, cost_;
  std::vector<int> route_of_, pos_of_;
  std::vector<int> pred_, succ_;  ///< each goal's neighbours in its route (ids) at the last refresh
  std::vector<long> touched_;
  std::vector<int> touch_log_;
  std::array<int, 3> top_{{0, -1, -1}};
  double total_ = 0;
  long clock_ = 0;
  std::vector<long> changed_;
};

/// Length of a route of robot r through `goals`, recomputed from the matrix (tests, checks).
double route_length(const Instance& ins, int r, const std::vector<int>& goals);

}  // namespace polymtsp::solvers::hgs
