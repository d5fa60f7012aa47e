#include "polymtsp/solvers/hgs/genetic.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "polymtsp/solvers/hgs/crossover.hpp"

namespace polymtsp::solvers::hgs {

Genetic::Genetic(const Instance& ins, const HgsParams& params, uint64_t seed, const StopCondition& stop, const Observer& observer)
    : ins_(ins),
      params_(params),
      stop_(stop),
      observer_(observer),
      rng_(seed),
      split_(ins),
      ls_(ins, params),
      population_(params, ins.eps()) {}

// Nearest neighbour from robot 0's start over the neighbour lists (a full scan when all of them
// are taken). Randomised (`noise` in [0, 1)): each step takes the second nearest free goal with
// probability `noise`, so that the initial population differs while starting from short tours
// (a local search from a random permutation costs ~10 times more moves). The clock is polled
// every 64 steps; a stop leaves the rest in id order.
std::vector<int> Genetic::nearest_neighbour_tour(double noise) {
  const int n = ins_.goals();
  std::vector<char> used(static_cast<size_t>(n) + 1, 0);
  std::vector<int> t;
  t.reserve(static_cast<size_t>(n));
  std::uniform_real_distribution<double> coin(0, 1);
  int cur = ins_.start(0);
  if (noise > 0) cur = std::uniform_int_distribution<int>(1, n)(rng_);
  for (int step = 0; step < n; ++step) {
    if (step % 64 == 0 && stop_.expired()) break;
    int next = -1;
    if (step > 0 || noise == 0) {
      const bool second = noise > 0 && coin(rng_) < noise;
      bool skipped = !second;
      if (cur >= 1 && cur <= n)
        for (int v : ins_.neighbours(cur))
          if (!used[static_cast<size_t>(v)]) {
            next = v;
            if (skipped) break;
            skipped = true;
          }
      if (next < 0)
        for (int v = 1; v <= n; ++v)
          if (!used[static_cast<size_t>(v)] && (next < 0 || ins_.d(cur, v) < ins_.d(cur, next))) next = v;
    } else {
      next = cur;
    }
    used[static_cast<size_t>(next)] = 1;
    t.push_back(next);
    cur = next;
  }
  for (int v = 1; v <= n; ++v)
    if (!used[static_cast<size_t>(v)]) t.push_back(v);
  return t;
}

Individual Genetic::educate(const std::vector<int>& tour) { return educate_routes(split_.split(tour)); }

Individual Genetic::educate_routes(std::vector<std::vector<int>> routes) {
  Routes s(ins_, std::move(routes));
  if (!ls_.run(s, rng_, stop_)) stopped_ = true;
  return Individual::from(s);
}

void Genetic::consider(const Individual& ind) {
  // The trace follows the best plan within every battery limit, which need not be the penalised
  // best (an over-limit best can rank above a feasible individual): record() keeps improvements.
  if (ind.feasible) trace_.record(stop_.elapsed(), ind.max_cost);
  if (!best_ || better(ind, *best_, ins_.eps())) {
    best_ = ind;
    since_best_ = 0;
  } else {
    ++since_best_;
  }
}

// A double bridge inside one route (Martin, Otto & Felten 1991): two consecutive segments of
// 1..kick_length goals each, the first starting at a goal drawn uniformly, trade places
// (A B C D -> A C B D); orientation is kept, so with segments longer than 3 goals it is no 2-opt
// or or-opt move the local search undoes at once. A route too short for it is left as it is.
void Genetic::double_bridge(Routes& s) {
  const int g = std::uniform_int_distribution<int>(1, ins_.goals())(rng_);
  const int r = s.route_of(g), p = s.pos_of(g), rest = s.size(r) - p;
  if (rest < 2) return;
  const int most = std::min(params_.kick_length, rest - 1);
  const int l1 = std::uniform_int_distribution<int>(1, most)(rng_);
  const int l2 = std::uniform_int_distribution<int>(1, std::min(params_.kick_length, rest - l1))(rng_);
  std::vector<int> goals = s.route(r);
  const auto b = goals.begin() + p;
  std::rotate(b, b + l1, b + l1 + l2);
  s.set_route(r, std::move(goals));
  s.finish();
}

// Iterated local search on the best individual (Lourenco, Martin & Stutzle 2003): each kick is
// repaired by local passes, which rescan only around its junctions (Routes::touched), and kept
// when better (longest route, then total). At n in the thousands an offspring's education takes
// about a second and is rarely better than its parents (measured at n = 6000, k = 5: no offspring
// improved on the first educated individual in 7 s), while a kick and its repair take
// milliseconds.
void Genetic::kick_best() {
  const double kicks = std::ceil(params_.kick_rate * ins_.goals());
  if (kicks <= 0 || !best_) return;
  Routes s(ins_, best_->routes);
  bool improved = false;
  for (double t = 0; t < kicks; ++t) {
    if (stop_.expired()) {
      stopped_ = true;
      break;
    }
    Routes trial = s;
    ls_.mark_seen(trial);
    double_bridge(trial);
    if (!ls_.descend_locally(trial, stop_)) {
      stopped_ = true;
      break;
    }
    if (lower_costs(trial.max_cost(), trial.total_cost(), s.max_cost(), s.total_cost(), ins_.eps())) {
      s = std::move(trial);
      improved = true;
    }
  }
  if (!improved) return;
  Individual ind = Individual::from(s);
  consider(ind);
  population_.add(std::move(ind));
}

bool Genetic::initial_population() {
  // Each (re)start's constructions get at most initial_share of the limit (infinite without one).
  const double until = std::isinf(stop_.limit()) ? stop_.limit() : stop_.elapsed() + params_.initial_share * stop_.limit();
  for (int i = 0; i < params_.initial; ++i) {
    if (population_.size() >= 2 && stop_.elapsed() > until) break;
    Individual ind = educate(nearest_neighbour_tour(i == 0 && !best_ ? 0.0 : params_.init_noise));
    consider(ind);
    population_.add(std::move(ind));
    if (stopped_) return false;
    // Kicks from the first individual on: at n = 6000 one education takes seconds, and a 10 s
    // budget was spent on two initial individuals before any kick (measured).
    kick_best();
    if (stopped_) return false;
  }
  return true;
}

Individual Genetic::run(SolveStatus& status, int& iterations, const std::vector<std::vector<int>>* seed) {
  status = SolveStatus::IterationLimit;
  iterations = 0;
  if (seed) {
    Individual ind = educate_routes(*seed);
    consider(ind);
    population_.add(std::move(ind));
  }
  if (!stopped_ && initial_population()) {
    for (; iterations < params_.iterations; ++iterations) {
      if (stop_.expired()) {
        stopped_ = true;
        break;
      }
      const Individual& a = population_.select(rng_);
      const Individual& b = population_.select(rng_);
      Individual child = educate(order_crossover(a.tour, b.tour, rng_));
      consider(child);
      population_.add(std::move(child));
      if (stopped_) break;
      kick_best();
      if (stopped_) break;
      if (observer_) {
        Snapshot snap;
        snap.iteration = iterations + 1;
        snap.elapsed_s = stop_.elapsed();
        if (!trace_.empty()) snap.best = trace_.points().back().objective;  // best feasible so far
        observer_(snap);
      }
      if (since_best_ >= params_.restart_after) {
        population_.clear();
        since_best_ = 0;
        if (!initial_population()) break;
      }
    }
  }
  if (stopped_) status = SolveStatus::TimeLimit;
  return *best_;
}

}  // namespace polymtsp::solvers::hgs
