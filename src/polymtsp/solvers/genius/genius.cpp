#include "polymtsp/solvers/genius/genius.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <random>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/problem/problem.hpp"
#include "polymtsp/solvers/genius/geni.hpp"

namespace polymtsp::solvers::genius {

// Choices the paper leaves open (documented in docs/ALGORITHMS.md as well):
// - Initial solution: cities in a random (seeded) order, each inserted by GENI into the tour
//   where the resulting longest tour is smallest (ties: smaller increase, lower tour index).
// - Neighbourhood of an iteration: every city of the current longest tour, moved (GENI
//   unstringing out, GENI insertion in) into each of its q nearest other tours (distance from
//   the city to the nearest vertex of the tour, depot included). Only such moves can shorten
//   the longest tour; the best admissible move is taken even when it worsens the objective.
// - Objective of a move: the resulting longest tour, ties by the total length change.
// - Tabu: after moving city v out of tour A, moving v back into A is tabu for a tenure drawn
//   uniformly from [7, 27] iterations. Aspiration: a tabu move is allowed when it gives a longest
//   tour shorter than the best found so far.
// - Post-optimisation (§6.1): US on the longest tour of the best solution; if it is then no longer
//   the longest, US on the new longest, until the tour just optimised stays the longest.
// - Insertion and removal costs are cached per (city, tour version) and recomputed only for
//   the tours a move changed.
// Fleet (issue 14), see RouteModel: every route is a cycle of the matrix holding its robot's
// anchors; the objective of a route is its time (length / speed, map units per speed unit: the
// world scale is common to all routes and left out) plus a penalty for length over max_length.

void check_memory(int m) {
  const double need_mb = memory_mb(m), limit_mb = problem::memory_limit_mb();
  if (need_mb > limit_mb)
    throw InputError(fmt::format(
        "problem too large for GENIUS: its distance matrix and neighbour lists need about {} MB ({} cities x {} x 12 bytes), {}",
        problem::format_megabytes(need_mb), m, m, problem::over_memory_limit(limit_mb)));
}

int matrix_nodes(int cities, const std::vector<RobotSpec>* fleet) {
  if (fleet)
    for (const RobotSpec& r : *fleet) cities += static_cast<int>(!r.closed());
  return cities;
}

double memory_mb(int cities) {
  const double pairs = static_cast<double>(cities) * cities;
  return pairs * (sizeof(double) + sizeof(int)) / (1024.0 * 1024.0);
}

namespace {

// Refuses what the search cannot run with, before any memory is spent on the matrix.
void check_params(const GeniusParams& prm) {
  if (prm.p < 1 || prm.q < 1 || prm.t_max < 0 || prm.tenure_min < 0 || prm.tenure_max < prm.tenure_min || prm.max_iterations < 0)
    throw InputError(fmt::format("bad GENIUS parameters p={} q={} Tmax={} tenure=[{}, {}]", prm.p, prm.q, prm.t_max,
                                 prm.tenure_min, prm.tenure_max));
}

// Multiplier of the length over a robot's max_length in its route's cost: 100 time units per
// unit of excess length (at the robot's speed), so an over-limit route is dearer than any feasible
// rebalancing the tabu search can find in a few moves, yet a penalised plan is still ranked (the
// best found is returned even if no feasible one is found; the facade then reports feasible:false).
constexpr double kLimitPenalty = 100;

// How GENIUS sees the fleet (issue 14). A route is a cycle of the distance matrix holding its
// robot's anchors and its goals:
//   closed (end == start):  s g1 .. gm             cycle length = route length
//   fixed end e != s:       s z e gm .. g1         z: a dummy node of the robot, |z s| = |z e| = 0
//   open end:               s z gm .. g1           |z s| = 0, so the cycle is s g1 .. gm + |gm z|
// Every other edge at a dummy costs M = 10 max|i j| + 1 (kept out of every real edge), so a cycle
// where z is not between s and e (or, open, next to s) costs M more than its valid repair: GENI
// never breaks the link, as a move touches at most 5 edges (each <= max|i j|) and valid moves
// always exist. An open route with goals has exactly one M edge (gm z): its length is the cycle
// length - M. Dummy z of robot r is matrix node m + its index among the non-closed robots (m =
// oracle cities); with a uniform fleet there is none, and matrix and search are today's.
struct RouteModel {
  struct Route {
    Tour anchors;  // matrix ids in cycle order: {s}, {s, z} (open) or {s, z, e} (fixed end)
    bool open = false;
    double speed = 1;
    double limit = std::numeric_limits<double>::infinity();  // max_length in map units
  };
  std::vector<Route> routes;
  int goals = 0;  // goals are ids 1..goals
  double M = 0;   // dummy edge length (0 without dummies)
  bool is_goal(int v) const { return v >= 1 && v <= goals; }
  // Route length (map units) of a cycle of `size` nodes and length `cycle_len`.
  double length(int r, double cycle_len, size_t size) const {
    const Route& R = routes[r];
    return R.open && size > R.anchors.size() ? cycle_len - M : cycle_len;
  }
  // The route's cost in the min-max objective: time, plus the penalty when over its limit.
  double cost(int r, double cycle_len, size_t size) const {
    const Route& R = routes[r];
    const double len = length(r, cycle_len, size);
    const double over = len > R.limit ? len - R.limit : 0.0;
    return over > 0 ? (len + kLimitPenalty * over) / R.speed : len / R.speed;
  }
};

// The model of a fleet: anchors and dummies as described at RouteModel. `scale` converts
// max_length (world units) to map units.
RouteModel route_model(const paths::Oracle& oracle, int goals, const std::vector<RobotSpec>& fleet, double scale) {
  RouteModel model;
  model.goals = goals;
  int dummy = oracle.city_count();
  for (const RobotSpec& rs : fleet) {
    RouteModel::Route R;
    R.anchors = {rs.start};
    if (!rs.closed()) R.anchors.push_back(dummy++);
    if (!rs.closed() && !rs.open()) R.anchors.push_back(rs.end);
    R.open = rs.open();
    R.speed = rs.speed;
    R.limit = rs.max_length / scale;
    model.routes.push_back(std::move(R));
  }
  return model;
}

// Matrix size of a model: the oracle's cities plus one dummy per non-closed robot.
int matrix_size(const paths::Oracle& oracle, const RouteModel& model) {
  int m = oracle.city_count();
  for (const auto& R : model.routes) m += static_cast<int>(R.anchors.size() > 1);
  return m;
}

// The oracle's city-city distances as a dense matrix, plus the dummies' rows (RouteModel): GENI
// and the tabu search read every pair many times. `stop` is polled per row; nullopt when it
// expires (solve then returns its fallback). The matrix grows row by row from a reservation:
// zero-filling it at once page-faults 288 MB at n = 6000 in one step (3 s on the 2-core VM, far
// beyond a hard time limit), row by row the same work is spread between polls. Sets model.M.
std::optional<DistanceMatrix> dense_distances(const paths::Oracle& oracle, RouteModel& model, const StopCondition& stop) {
  const int m = oracle.city_count(), size = matrix_size(oracle, model);
  std::vector<double> dm;
  dm.reserve(static_cast<size_t>(size) * size);
  double longest = 0;
  for (int i = 0; i < m; ++i) {
    if (stop.expired()) return std::nullopt;
    for (int j = 0; j < m; ++j) {
      const double dij = i == j ? 0.0 : oracle.city_distance(i, j);
      dm.push_back(dij);
      longest = std::max(longest, dij);
    }
    dm.resize(dm.size() + static_cast<size_t>(size - m), 0.0);  // dummy columns, set below
  }
  if (size == m) return DistanceMatrix(m, std::move(dm));
  model.M = 10 * longest + 1;
  dm.resize(static_cast<size_t>(size) * size, 0.0);
  auto set = [&](int a, int b, double v) { dm[static_cast<size_t>(a) * size + b] = dm[static_cast<size_t>(b) * size + a] = v; };
  for (int z = m; z < size; ++z)
    for (int j = 0; j < size; ++j) set(z, j, j == z ? 0.0 : model.M);
  for (const auto& R : model.routes)
    for (size_t a = 1; a < R.anchors.size(); ++a) set(R.anchors[1], R.anchors[a == 1 ? 0 : a], 0.0);
  return DistanceMatrix(size, std::move(dm));
}

// A solution: one cycle per robot (its anchors and goals) with its length and its cost
// (RouteModel::cost).
struct Tours {
  const RouteModel* model;
  std::vector<Tour> tours;
  std::vector<double> len, cost;
  explicit Tours(const RouteModel& m) : model(&m), len(m.routes.size(), 0.0), cost(m.routes.size(), 0.0) {
    for (const auto& R : m.routes) tours.push_back(R.anchors);
  }
  int size() const { return static_cast<int>(tours.size()); }
  // Sets the cycle length of route r (its tour already updated) and its cost.
  void set_length(int r, double l) {
    len[r] = l;
    cost[r] = model->cost(r, l, tours[r].size());
  }
  int longest() const { return static_cast<int>(std::max_element(cost.begin(), cost.end()) - cost.begin()); }
  double max_cost() const { return *std::max_element(cost.begin(), cost.end()); }
  // Every route within its limit (O(k)); max_cost() is then the longest route time / scale.
  bool feasible() const {
    for (int r = 0; r < size(); ++r)
      if (model->length(r, len[r], tours[r].size()) > model->routes[r].limit) return false;
    return true;
  }
  // Adds this solution to `trace` when feasible: its longest time in seconds (x scale).
  void record(Trace& trace, const StopCondition& stop, double scale) const {
    if (feasible()) trace.record(stop.elapsed(), max_cost() * scale);
  }
};

// The cities 1..n in a random (seeded) order: the construction's insertion order. Drawn even when
// a start solution replaces the construction, so the tabu tenures draw from the same point of
// the seeded stream either way (same seed, same plan, as before start solutions existed).
std::vector<int> insertion_order(int n, std::mt19937_64& rng) {
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i + 1;
  for (int i = n - 1; i > 0; --i) std::swap(order[i], order[rng() % static_cast<uint64_t>(i + 1)]);
  return order;
}

// A hybrid's start (one goal list per robot, oracle ids, anchors excluded, every goal once) as
// cycles, each improved by US. Throws InputError when the lists are not a partition of the goals.
Tours start_tours(const Geni& geni, const RouteModel& model, const std::vector<std::vector<int>>& start,
                  const StopCondition& stop) {
  const int k = static_cast<int>(model.routes.size());
  if (static_cast<int>(start.size()) != k)
    throw InputError(fmt::format("start solution has {} tours for k = {}", start.size(), k));
  Tours s(model);
  std::vector<int> seen(model.goals + 1, 0);
  for (int r = 0; r < k; ++r) {
    Tour& t = s.tours[r];
    // Cycle order of RouteModel: s g1 .. gm, then e z or z.
    t.assign(1, model.routes[r].anchors[0]);
    for (int c : start[r]) {
      if (!model.is_goal(c) || seen[c]++) throw InputError("start solution is not a partition of the cities");
      t.push_back(c);
    }
    const Tour& an = model.routes[r].anchors;
    for (size_t i = an.size(); i-- > 1;) t.push_back(an[i]);
    s.set_length(r, geni.unstring_string(t, &stop));
  }
  for (int c = 1; c <= model.goals; ++c)
    if (!seen[c]) throw InputError("start solution misses a city");
  return s;
}

// Inserts v at its cheapest position (plain insertion) into the currently cheapest route. O(t).
void insert_cheapest(const DistanceMatrix& D, Tours& s, int v) {
  const int r = static_cast<int>(std::min_element(s.cost.begin(), s.cost.end()) - s.cost.begin());
  Tour& t = s.tours[r];
  size_t best_at = 0;
  double best = INFINITY;
  for (size_t i = 0; i < t.size(); ++i) {
    const int a = t[i], b = t[(i + 1) % t.size()];
    const double delta = D(a, v) + D(v, b) - (t.size() > 1 ? D(a, b) : 0.0);
    if (delta < best) {
      best = delta;
      best_at = i;
    }
  }
  t.insert(t.begin() + static_cast<long>(best_at) + 1, v);
  s.set_length(r, tour_length(D, t));
}

// The initial solution: each city of `order` inserted by GENI into the route where the largest
// route cost afterwards is smallest (ties: smaller increase, lower route index). `stop` is polled
// per insertion; when it expires the remaining cities go in by cheapest plain insertion into the
// cheapest route (a complete solution at once) and false is returned.
bool construct(const Geni& geni, const std::vector<int>& order, const StopCondition& stop, Tours& s) {
  const DistanceMatrix& D = geni.distances();
  const RouteModel& model = *s.model;
  const int k = s.size();
  std::vector<std::unique_ptr<TourIndex>> ix(k);
  for (int r = 0; r < k; ++r) ix[r] = std::make_unique<TourIndex>(geni, s.tours[r]);
  Tour tmp;
  for (size_t at = 0; at < order.size(); ++at) {
    if (stop.expired()) {
      for (; at < order.size(); ++at) insert_cheapest(D, s, order[at]);
      return false;
    }
    const int v = order[at];
    int best = 0;
    double bestL = INFINITY, bestd = INFINITY;
    for (int r = 0; r < k; ++r) {
      const double dlt = geni.insert(*ix[r], v, nullptr);
      double L = model.cost(r, s.len[r] + dlt, s.tours[r].size() + 1);
      for (int o = 0; o < k; ++o)
        if (o != r) L = std::max(L, s.cost[o]);
      if (L < bestL || (L == bestL && dlt < bestd)) {
        bestL = L;
        bestd = dlt;
        best = r;
      }
    }
    geni.insert(*ix[best], v, &tmp);
    s.tours[best].swap(tmp);
    s.set_length(best, tour_length(D, s.tours[best]));
    ix[best] = std::make_unique<TourIndex>(geni, s.tours[best]);
  }
  return true;
}

// A move of the tabu search: city v out of tour `from` (the longest) into tour `to`.
struct Move {
  int v = -1, from = -1, to = -1;
};

// The min-max tabu search (paper §4.1; neighbourhood, objective, tabu rule and aspiration as
// listed at the top of this file). Keeps the best solution seen.
class TabuSearch {
 public:
  TabuSearch(const Geni& geni, const GeniusParams& prm, Tours s)
      : geni_(geni),
        D_(geni.distances()),
        prm_(prm),
        k_(s.size()),
        s_(std::move(s)),
        best_(s_),
        best_L_(s_.max_cost()),
        version_(k_, 0),
        index_(k_),
        index_version_(k_, -1),
        ins_(static_cast<size_t>(D_.size()) * k_),
        rem_(static_cast<size_t>(D_.size()) * k_),
        tabu_until_(static_cast<size_t>(D_.size()) * k_, -1) {}

  /// Iterates until t_max iterations in a row find no better largest route cost, max_iterations
  /// are done, every move is tabu, or `stop` expires (polled per iteration and per candidate city
  /// of an iteration: one iteration of genius-quality costs ~0.1 s at t = 2000). Returns
  /// TimeLimit, IterationLimit or else Converged. Each better feasible solution goes into `trace` (scale:
  /// world units per map unit, so that its points are seconds).
  SolveStatus run(const StopCondition& stop, std::mt19937_64& rng, Trace& trace, double scale) {
    int no_improve = 0;
    while (no_improve < prm_.t_max && iterations_ < prm_.max_iterations && k_ > 1) {
      if (stop.expired()) return SolveStatus::TimeLimit;
      const Move mv = best_move(stop);
      if (stop.expired()) return SolveStatus::TimeLimit;  // the scan may be partial: no move
      if (mv.v < 0) break;                                // every move tabu
      apply(mv, rng);
      // Every feasible tabu solution, not only a new penalised best: the trace follows the best
      // plan within the battery limits (record() keeps improvements only; O(k) per iteration).
      s_.record(trace, stop, scale);
      const double L = s_.max_cost();
      if (L < best_L_ * (1 - 1e-12)) {
        best_L_ = L;
        best_ = s_;
        no_improve = 0;
      } else {
        ++no_improve;
      }
    }
    return iterations_ >= prm_.max_iterations ? SolveStatus::IterationLimit : SolveStatus::Converged;
  }

  const Tours& best() const { return best_; }
  long iterations() const { return iterations_; }

 private:
  size_t idx(int v, int r) const { return static_cast<size_t>(v) * k_ + r; }

  // Tour indexes (positions + neighbour lists), rebuilt only when a move changed the tour.
  const TourIndex& index(int r) {
    if (index_version_[r] != version_[r]) {
      index_[r] = std::make_unique<TourIndex>(geni_, s_.tours[r]);
      index_version_[r] = version_[r];
    }
    return *index_[r];
  }

  // The q tours other than A nearest to city v (distance from v to the tour's nearest vertex),
  // into near_.
  void nearest_tours(int v, int A) {
    near_.clear();
    for (int r = 0; r < k_; ++r) {
      if (r == A) continue;
      double dn = INFINITY;
      for (int x : s_.tours[r]) dn = std::min(dn, D_(v, x));
      near_.emplace_back(dn, r);
    }
    std::sort(near_.begin(), near_.end());
    if (static_cast<int>(near_.size()) > prm_.q) near_.resize(prm_.q);
  }

  // The best admissible move out of the costliest route: smallest resulting largest route cost,
  // ties by the smaller total length change; v = -1 when every move is tabu.
  Move best_move(const StopCondition& stop) {
    const RouteModel& model = *s_.model;
    const int A = s_.longest();
    const size_t size_a = s_.tours[A].size();
    double best_obj = INFINITY, best_sum = INFINITY;
    Move best;
    for (int at = 0; at < static_cast<int>(size_a); ++at) {
      const int v = s_.tours[A][at];
      if (!model.is_goal(v)) continue;
      if (stop.expired()) return {};
      Cache& cr = rem_[idx(v, A)];
      if (cr.version != version_[A]) cr = {version_[A], geni_.remove(index(A), at, nullptr)};
      nearest_tours(v, A);
      for (const auto& [dn, B] : near_) {
        Cache& ci = ins_[idx(v, B)];
        if (ci.version != version_[B]) ci = {version_[B], geni_.insert(index(B), v, nullptr)};
        double obj = std::max(model.cost(A, s_.len[A] + cr.delta, size_a - 1),
                              model.cost(B, s_.len[B] + ci.delta, s_.tours[B].size() + 1));
        for (int r = 0; r < k_; ++r)
          if (r != A && r != B) obj = std::max(obj, s_.cost[r]);
        const bool tabu = tabu_until_[idx(v, B)] > iterations_;
        if (tabu && !(obj < best_L_)) continue;  // aspiration: only if it beats the best found
        const double sum = cr.delta + ci.delta;
        if (obj < best_obj || (obj == best_obj && sum < best_sum)) {
          best_obj = obj;
          best_sum = sum;
          best = {v, A, B};
        }
      }
    }
    return best;
  }

  // Makes the move (GENI unstringing out, GENI insertion in) and makes moving v back tabu for a
  // tenure drawn uniformly from [tenure_min, tenure_max].
  void apply(const Move& mv, std::mt19937_64& rng) {
    const int A = mv.from, B = mv.to;
    const int at = static_cast<int>(std::find(s_.tours[A].begin(), s_.tours[A].end(), mv.v) - s_.tours[A].begin());
    geni_.remove(index(A), at, &tmp_);
    s_.tours[A].swap(tmp_);
    geni_.insert(index(B), mv.v, &tmp_);
    s_.tours[B].swap(tmp_);
    s_.set_length(A, tour_length(D_, s_.tours[A]));
    s_.set_length(B, tour_length(D_, s_.tours[B]));
    ++version_[A];
    ++version_[B];
    // 64-bit span: tenure_max - tenure_min + 1 overflows int for tenure = [0, INT_MAX].
    const uint64_t span = static_cast<uint64_t>(static_cast<int64_t>(prm_.tenure_max) - prm_.tenure_min) + 1;
    const long tenure = prm_.tenure_min + static_cast<long>(rng() % span);
    tabu_until_[idx(mv.v, A)] = iterations_ + 1 + tenure;
    ++iterations_;
  }

  // A cached insertion or removal cost, valid while its tour has this version.
  struct Cache {
    long version = -1;
    double delta = 0;
  };

  const Geni& geni_;
  const DistanceMatrix& D_;
  const GeniusParams& prm_;
  const int k_;
  Tours s_;  // current solution
  Tours best_;
  double best_L_;
  long iterations_ = 0;
  std::vector<long> version_;  // per tour, bumped by every move changing it
  std::vector<std::unique_ptr<TourIndex>> index_;
  std::vector<long> index_version_;
  std::vector<Cache> ins_, rem_;  // per (city, tour)
  std::vector<long> tabu_until_;  // per (city, tour): moving the city into the tour is tabu before this iteration
  std::vector<std::pair<double, int>> near_;
  Tour tmp_;
};

// Post-optimisation (§6.1): US on the longest tour, again on the new longest while the tour just
// optimised stops being the longest. `stop` is polled per US step; returns false when it expired.
bool post_optimise(const Geni& geni, Tours& s, const StopCondition& stop) {
  std::vector<char> done(s.size(), 0);
  for (;;) {
    const int A = s.longest();
    if (done[A]) return true;
    s.set_length(A, geni.unstring_string(s.tours[A], &stop));
    done[A] = 1;
    if (stop.expired()) return false;
    if (s.longest() == A) return true;
  }
}

// The solver's output shape: the goals of each cycle in route order, from the robot's start away
// from its dummy (RouteModel), anchors and dummies dropped. For a closed route that is the cycle
// rotated to start at the start, as before fleets existed.
std::vector<std::vector<int>> routes_of(const RouteModel& model, const std::vector<Tour>& tours) {
  std::vector<std::vector<int>> out(tours.size());
  for (size_t r = 0; r < tours.size(); ++r) {
    const Tour& t = tours[r];
    const int n = static_cast<int>(t.size());
    const auto& an = model.routes[r].anchors;
    const int at = static_cast<int>(std::find(t.begin(), t.end(), an[0]) - t.begin());
    const int step = an.size() > 1 && t[(at + 1) % n] == an[1] ? -1 : 1;
    for (int i = 1; i < n; ++i) {
      const int v = t[((at + step * i) % n + n) % n];
      if (model.is_goal(v)) out[r].push_back(v);
    }
  }
  return out;
}

// The largest route cost (RouteModel::cost, from the oracle's distances) of goal lists per robot.
double plan_cost(const paths::Oracle& oracle, const RouteModel& model, const std::vector<RobotSpec>& fleet,
                 const std::vector<std::vector<int>>& routes) {
  double worst = 0;
  for (size_t r = 0; r < routes.size(); ++r) {
    const RouteModel::Route& R = model.routes[r];
    const double len = route_length(oracle, fleet[r], routes[r]);
    // As RouteModel::cost, with the route's own length (no dummy edge to take off).
    const double over = len > R.limit ? len - R.limit : 0.0;
    worst = std::max(worst, (len + kLimitPenalty * over) / R.speed);
  }
  return worst;
}

}  // namespace

SolveResult solve(const paths::Oracle& oracle, int k, const GeniusParams& prm, const StopCondition& stop, uint64_t seed,
                  const std::vector<std::vector<int>>* start, const FleetInput& fleet_in, double scale) {
  const int n = fleet_in.goals >= 0 ? fleet_in.goals : oracle.city_count() - 1;
  check_robots(k, n);
  check_params(prm);
  const std::vector<RobotSpec> fleet = fleet_in.fleet ? *fleet_in.fleet : uniform_fleet(k);
  if (static_cast<int>(fleet.size()) != k) throw InputError(fmt::format("fleet has {} robots for k = {}", fleet.size(), k));
  RouteModel model = route_model(oracle, n, fleet, scale);
  check_memory(matrix_size(oracle, model));
  SolveResult res;
  // Out of time before GENI's lists exist: a given start is the best result so far, else the sweep.
  auto timed_out = [&] {
    res.status = SolveStatus::TimeLimit;
    res.tours = start ? *start : sweep_tours(oracle, n, fleet);
    return res;
  };
  const std::optional<DistanceMatrix> D = dense_distances(oracle, model, stop);
  if (!D) return timed_out();
  const Geni geni(*D, prm.p, &stop);
  if (!geni.complete()) return timed_out();
  std::mt19937_64 rng(seed);
  const std::vector<int> order = insertion_order(n, rng);
  Tours s(model);
  bool built = true;
  if (start)
    s = start_tours(geni, model, *start, stop);
  else
    built = construct(geni, order, stop, s);
  res.start_objective = s.max_cost();
  s.record(res.trace, stop, scale);
  TabuSearch tabu(geni, prm, std::move(s));
  res.status = built ? tabu.run(stop, rng, res.trace, scale) : SolveStatus::TimeLimit;
  Tours best = tabu.best();
  if (!post_optimise(geni, best, stop)) res.status = SolveStatus::TimeLimit;
  best.record(res.trace, stop, scale);
  res.iterations = static_cast<int>(tabu.iterations());
  res.tours = routes_of(model, best.tours);
  // A construction cut short by the limit finished by plain insertions can be worse than the
  // sweep: the better of the two is the best solution so far.
  if (!built && !start) {
    std::vector<std::vector<int>> sweep = sweep_tours(oracle, n, fleet);
    if (plan_cost(oracle, model, fleet, sweep) < plan_cost(oracle, model, fleet, res.tours)) res.tours = std::move(sweep);
  }
  return res;
}

}  // namespace polymtsp::solvers::genius
