#include "polymtsp/solvers/som/som.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include "polymtsp/geometry/error.hpp"

namespace polymtsp::solvers::som {

using paths::Node;
using paths::Oracle;

namespace {

// Presentations between two polls of the stop condition inside an epoch (a poll reads the clock,
// about 25 ns; a presentation scans all k m >= 3 k nodes).
constexpr int kStopCheckEvery = 16;

void check_params(const SomParams& p, int k, int n) {
  auto bad = [](const char* field, double v, const char* limits) {
    throw InputError(fmt::format("SOM parameter {} = {} is outside its limits {}", field, v, limits));
  };
  check_robots(k, n);
  if (!(p.nodes_per_city > 0) || !std::isfinite(p.nodes_per_city)) bad("nodes_per_city", p.nodes_per_city, "(0, inf)");
  if (!(p.mu > 0 && p.mu <= 1)) bad("mu", p.mu, "(0, 1]");
  if (!(p.alpha > 0 && p.alpha < 1)) bad("alpha", p.alpha, "(0, 1)");
  if (!(p.neighbourhood > 0 && p.neighbourhood < 0.5)) bad("neighbourhood", p.neighbourhood, "(0, 0.5)");
  if (!(p.delta >= 0) || !std::isfinite(p.delta)) bad("delta", p.delta, "[0, inf)");
  if (p.max_epochs < 1) bad("max_epochs", p.max_epochs, ">= 1");
  if (!(p.gain_a + p.gain_b * n > 0)) bad("gain_a + gain_b n", p.gain_a + p.gain_b * n, "(0, inf)");
  if (!(p.init_radius >= 0 && p.init_radius < 1)) bad("init_radius", p.init_radius, "[0, 1)");
}

// Nodes per ring m = 2.5 n / k (§6, nodes_per_city = 2.5), at least 3.
int ring_nodes(const SomParams& p, int goals, int k) {
  return std::max(3, static_cast<int>(std::ceil(p.nodes_per_city * goals / k)));
}

// Every goal and anchor needs its own winner in an epoch (inhibition, §4.2): k m nodes must cover
// them, or an epoch would run out of nodes. (The paper's 2.5 n / k always does; a library caller's
// nodes_per_city below 1 may not.)
void check_ring_nodes(const SomParams& p, int goals, const std::vector<RobotSpec>& fleet) {
  const int k = static_cast<int>(fleet.size()), m = ring_nodes(p, goals, k);
  long long winners = goals;
  for (const RobotSpec& rs : fleet) winners += !rs.closed() && !rs.open() ? 2 : 1;
  if (static_cast<long long>(k) * m < winners)
    throw InputError(
        fmt::format("SOM parameter nodes_per_city = {} gives {} nodes per ring, {} in all: fewer than the {} winners "
                    "of an epoch ({} goals and {} start/end anchors)",
                    p.nodes_per_city, m, static_cast<long long>(k) * m, winners, goals, winners - goals));
}

// The fleet (issue 14) in the network: ring r is anchored at its robot's start, as the paper's
// rings are at the depot (§4.2: each epoch, the ring's node nearest to the depot wins it and is
// adapted towards it). A closed route keeps that ring. A route that is not closed is a chain of
// the same m nodes: node 0 is its start anchor (it wins the start every epoch), node m-1 wins the
// fixed end every epoch (a second anchored node) or, for an open route, is a free end that no
// anchor pulls back; neighbourhoods (eq. 7) and ring lengths do not wrap from m-1 to 0.
// Winner selection (eq. 6) weighs rings by route TIME, ring length / speed (speeds of 1: the
// paper's lengths, bit for bit).
class Network {
 public:
  Network(const Oracle& o, const std::vector<RobotSpec>& fleet, int goals, double scale, double diagonal, const SomParams& p,
          uint64_t seed)
      : o_(o), P_(p), fleet_(fleet), k_(static_cast<int>(fleet.size())), n_(goals), scale_(scale), rng_(seed) {
    const int k = k_;
    m_ = ring_nodes(p, n_, k);
    nodes_.resize(static_cast<size_t>(k_) * m_);
    node_city_.assign(nodes_.size(), -1);
    city_node_.assign(n_ + 1, -1);
    depot_node_.assign(k_, -1);
    inhibit_.assign(nodes_.size(), 0.0);
    xs_.assign(nodes_.size(), 0.0);
    ys_.assign(nodes_.size(), 0.0);
    ring_len_.assign(k_, 0.0);
    stale_.assign(k_, 1);
    factor_.assign(k_, 1.0);
    edge_len_.assign(nodes_.size(), 0.0);
    // §4.2: rings start as small circles around the depot (here: their robot's start), each with
    // its own random phase. A node that would fall outside W is pulled towards the start until it
    // is inside.
    const double r0 = p.init_radius * diagonal;
    std::uniform_real_distribution<double> U(0.0, 1.0);
    for (int r = 0; r < k_; ++r) {
      const geometry::Point d = o.city(fleet_[r].start);
      const Node depot_node = o.make_node(d);
      const double phase = 2 * std::numbers::pi * U(rng_);
      for (int j = 0; j < m_; ++j) {
        const double th = phase + 2 * std::numbers::pi * j / m_;
        Node v = depot_node;
        for (double s = 1.0; s > 1e-3; s *= 0.5) {
          const geometry::Point q{d.x + s * r0 * std::cos(th), d.y + s * r0 * std::sin(th)};
          try {
            v = o.make_node(q);
            break;
          } catch (const InputError&) {
          }
        }
        set_node(idx(r, j), v);
      }
    }
    gain_ = p.gain_a + p.gain_b * n_;
  }

  int m() const { return m_; }
  size_t idx(int r, int j) const { return static_cast<size_t>(r) * m_ + j; }

  // One learning epoch of Algorithm 1. Returns the epoch error in world units, or nothing when
  // `stop` expired during the epoch (checked every kStopCheckEvery presentations: an epoch costs
  // O(n k m) = O(2.5 n^2) node distances, 25 s at n = 10^5, so between epochs is too coarse).
  std::optional<double> epoch(const StopCondition& stop) {
    double error = 0;
    refresh_all();  // both schedules start an epoch from fresh lengths
    std::fill(inhibit_.begin(), inhibit_.end(), 0.0);
    for (int r = 0; r < k_; ++r) error = std::max(error, present_anchors(r));
    // The other cities in a fresh random permutation (Fisher–Yates on mt19937_64: portable).
    perm_.resize(n_);
    for (int i = 0; i < n_; ++i) perm_[i] = i + 1;
    for (int i = n_ - 1; i > 0; --i) std::swap(perm_[i], perm_[rng_() % static_cast<uint64_t>(i + 1)]);
    for (int i = 0; i < n_; ++i) {
      if (i % kStopCheckEvery == kStopCheckEvery - 1 && stop.expired()) return std::nullopt;
      const int c = perm_[i];
      const auto [g, dist] = select_winner(c);
      error = std::max(error, dist * scale_);
      const int r = g / m_, j = g % m_;
      associate(g, c, r);
      const int moved = adapt(r, j, c);
      inhibit_[g] = INFINITY;
      if (P_.refresh == RingRefresh::PerPresentation) refresh_after(r, j, moved);
    }
    gain_ *= (1.0 - P_.alpha);
    return error;
  }

  double gain() const { return gain_; }

  std::vector<std::vector<Node>> rings() const {
    std::vector<std::vector<Node>> out(k_);
    for (int r = 0; r < k_; ++r)
      out[r].assign(nodes_.begin() + static_cast<long>(idx(r, 0)), nodes_.begin() + static_cast<long>(idx(r, 0) + m_));
    return out;
  }

  // Final tours: goals ordered by their winners along each ring, starting after the start's
  // winner (a chain: from node 0). After a complete epoch every goal has a distinct winner from
  // that epoch.
  std::vector<std::vector<int>> tours() const {
    std::vector<std::vector<int>> out(k_);
    for (int r = 0; r < k_; ++r) {
      const int start = chain(r) ? m_ - 1 : depot_node_[r] >= 0 ? depot_node_[r] % m_ : 0;
      for (int s = 1; s <= m_; ++s) {
        const int c = node_city_[idx(r, (start + s) % m_)];
        if (is_goal(c)) out[r].push_back(c);
      }
    }
    return out;
  }

 private:
  bool chain(int r) const { return !fleet_[r].closed(); }
  bool is_goal(int c) const { return c >= 1 && c <= n_; }

  // The anchors of ring r at the start of an epoch: each wins its node, which is adapted towards
  // it and inhibited for the epoch. Closed ring: the node nearest to the start (the paper's depot
  // rule); chain: node 0 for the start and node m-1 for a fixed end. Returns the largest
  // anchor-node distance (world units) for the epoch error.
  double present_anchors(int r) {
    const RobotSpec& rs = fleet_[r];
    if (!chain(r)) {
      int best = -1;
      double bd = INFINITY;
      for (int j = 0; j < m_; ++j) {
        const double dd = o_.node_city(nodes_[idx(r, j)], rs.start);
        if (dd < bd) {
          bd = dd;
          best = j;
        }
      }
      associate(static_cast<int>(idx(r, best)), rs.start, r);
      pull_anchor(r, best, rs.start);
      return bd * scale_;
    }
    double err = o_.node_city(nodes_[idx(r, 0)], rs.start) * scale_;
    pull_anchor(r, 0, rs.start);
    if (!rs.open()) {
      err = std::max(err, o_.node_city(nodes_[idx(r, m_ - 1)], rs.end) * scale_);
      pull_anchor(r, m_ - 1, rs.end);
    }
    return err;
  }

  // Adapts node j of ring r and its neighbourhood towards anchor city c and inhibits node j.
  void pull_anchor(int r, int j, int c) {
    const int moved = adapt(r, j, c);
    inhibit_[idx(r, j)] = INFINITY;
    if (P_.refresh == RingRefresh::PerPresentation) refresh_after(r, j, moved);
  }

  // Eq. (6): argmin over non-inhibited nodes of |c, v| (1 + (l_v - l_avg) / l_avg) = |c, v| l_v / l_avg.
  // Ties by (distance, node index), so rings of zero length still pick their nearest node.
  // |c, v| is the path length in W, never below the Euclidean distance, so candidates whose
  // Euclidean key cannot beat the best exact key are skipped: the result equals a full scan.
  std::pair<int, double> select_winner(int c) {
    // Route times l / speed in place of the paper's lengths (speed 1: exactly the lengths).
    double lavg = 0;
    for (int r = 0; r < k_; ++r) lavg += ring_len_[r] / fleet_[r].speed;
    lavg /= k_;
    for (int r = 0; r < k_; ++r) factor_[r] = lavg > 0 ? ring_len_[r] / fleet_[r].speed / lavg : 1.0;
    const geometry::Point pc = o_.city(c);
    struct Key {
      double score, dist;
      size_t g;
      bool operator<(const Key& o) const {
        if (score != o.score) return score < o.score;
        if (dist != o.dist) return dist < o.dist;
        return g < o.g;
      }
    };
    auto exact = [&](size_t g) {
      const double d = o_.node_city(nodes_[g], c);
      return Key{d * factor_[g / m_], d, g};
    };
    const size_t M = nodes_.size();
    s2_.resize(M);
    e2_.resize(M);
    // Pass 1: Euclidean lower keys, squared (e2 = |c, v|^2, s2 = e2 factor^2; +inf for inhibited
    // nodes: adding inhibit_ = 0 leaves the product as it is). Branch-free over flat coordinate
    // arrays, so the compiler vectorises it.
    for (int r = 0; r < k_; ++r) {
      const double f2 = factor_[r] * factor_[r];
      const size_t g0 = idx(r, 0), g1 = g0 + m_;
      for (size_t g = g0; g < g1; ++g) {
        const double dx = xs_[g] - pc.x, dy = ys_[g] - pc.y;
        const double e2 = dx * dx + dy * dy;
        e2_[g] = e2;
        s2_[g] = e2 * f2 + inhibit_[g];
      }
    }
    // The node of least lower key (s2, then e2, then index) among the non-inhibited ones. The
    // branch is rarely taken once a finite key is found (inhibited keys are +inf).
    size_t first = M;
    double min_s = INFINITY, min_e = INFINITY;
    for (size_t g = 0; g < M; ++g) {
      const double s2 = s2_[g];
      if (s2 <= min_s && inhibit_[g] == 0.0 && (first == M || s2 < min_s || e2_[g] < min_e)) {
        first = g;
        min_s = s2;
        min_e = e2_[g];
      }
    }
    // Only NaN keys (a NaN ring factor) are skipped by that scan: take the first node left, as a
    // scan without lower keys would (check_ring_nodes leaves a node for every presentation).
    for (size_t g = 0; first == M && g < M; ++g)
      if (inhibit_[g] == 0.0) first = g;
    // Pass 2: candidates whose lower key does not exceed the best exact key, cheapest first.
    Key best = exact(first);
    cand_.clear();
    const double bs2 = best.score * best.score, bd2 = best.dist * best.dist;
    for (size_t g = 0; g < M; ++g) {
      if (s2_[g] < bs2 || (s2_[g] == bs2 && e2_[g] <= bd2))
        if (g != first && inhibit_[g] == 0.0) cand_.push_back(g);
    }
    auto lower = [&](size_t a, size_t b) {
      if (s2_[a] != s2_[b]) return s2_[a] < s2_[b];
      if (e2_[a] != e2_[b]) return e2_[a] < e2_[b];
      return a < b;
    };
    std::sort(cand_.begin(), cand_.end(), lower);
    for (size_t h : cand_) {
      const double s2 = best.score * best.score, d2 = best.dist * best.dist;
      if (s2_[h] > s2 || (s2_[h] == s2 && e2_[h] > d2)) break;
      const Key kx = exact(h);
      if (kx < best) best = kx;
    }
    return {static_cast<int>(best.g), best.dist};
  }

  // Eq. (7) along collision-free paths (§5): the winner and its ring neighbours at ring distance
  // d < neighbourhood * m move the fraction mu f(G, d) of their node-city path, f = exp(-d^2/G^2).
  // f decreases in d; once it underflows to 0 the remaining moves are exact no-ops and skipped.
  // Returns the largest ring distance d of a moved node.
  int adapt(int r, int j, int c) {
    const double limit = P_.neighbourhood * m_;
    int moved = 0;
    // f(G, d) is tabulated once per epoch (G changes only between epochs): same values as
    // evaluating exp here, without millions of exp calls.
    if (f_gain_ != gain_) {
      f_gain_ = gain_;
      f_table_.clear();
      for (int d = 0; d < limit; ++d) f_table_.push_back(std::exp(-(static_cast<double>(d) * d) / (gain_ * gain_)));
    }
    for (int d = 0; d < limit; ++d) {
      const double f = f_table_[d];
      if (f == 0.0) break;
      moved = d;
      const double t = P_.mu * f;
      if (d == 0) {
        move(idx(r, j), c, t);
        continue;
      }
      if (chain(r)) {
        // Chain neighbours j + d and j - d that exist (no wrap).
        if (j + d < m_) move(idx(r, j + d), c, t);
        if (j - d >= 0) move(idx(r, j - d), c, t);
        continue;
      }
      // Ring neighbours j + d and j - d (d < m: one wrap at most, no division).
      const int a = j + d >= m_ ? j + d - m_ : j + d, b = j - d < 0 ? j - d + m_ : j - d;
      move(idx(r, a), c, t);
      if (b != a) move(idx(r, b), c, t);
    }
    return moved;
  }

  // Node g's position, mirrored in the flat coordinate arrays of the winner search.
  void set_node(size_t g, const Node& v) {
    nodes_[g] = v;
    xs_[g] = v.p.x;
    ys_[g] = v.p.y;
  }
  void move(size_t g, int c, double t) { set_node(g, o_.move_toward_city(nodes_[g], c, t)); }

  // §5 (SOM-cc): a node keeps its city until it wins another one; a city keeps its node until
  // another node wins it. A closed ring's start (the paper's depot) has one winner per ring.
  // Every change of node_city_ marks its ring stale for the SOM-cc length (refresh()).
  void associate(int g, int c, int r) {
    const int old = node_city_[g];
    if (is_goal(old) && old != c) city_node_[old] = -1;
    if (old >= 0 && !is_goal(old)) {
      for (int q = 0; q < k_; ++q)
        if (depot_node_[q] == g) depot_node_[q] = -1;
    }
    if (is_goal(c)) {
      const int prev = city_node_[c];
      if (prev >= 0 && prev != g) clear_city(prev);
      city_node_[c] = g;
    } else {
      const int prev = depot_node_[r];
      if (prev >= 0 && prev != g) clear_city(prev);
      depot_node_[r] = g;
    }
    if (old != c) {
      node_city_[g] = c;
      stale_[g / m_] = 1;
    }
  }

  void clear_city(int g) {
    if (node_city_[g] == -1) return;
    node_city_[g] = -1;
    stale_[g / m_] = 1;
  }

  void refresh_all() {
    for (int r = 0; r < k_; ++r) refresh(r);
  }

  // After adapting nodes j-moved .. j+moved of ring r. SOM-nm: only the ring edges touching a
  // moved node change, so only those node-node lengths are recomputed; the sum is then redone
  // in ring order, so the value equals a full refresh exactly.
  void refresh_after(int r, int j, int moved) {
    if (P_.ring_length == RingLength::NodeNode) {
      const int span = std::min(m_, 2 * moved + 2);
      for (int s = 0; s < span; ++s) {
        const int e = ((j - moved - 1 + s) % m_ + m_) % m_;  // edge e joins nodes e and e+1
        edge_len_[idx(r, e)] = edge_length(r, e);
      }
      double len = 0;
      for (int e = 0; e < m_; ++e) len += edge_len_[idx(r, e)];
      ring_len_[r] = len;
    } else {
      refresh(r);
    }
  }

  // Node-node length of ring edge (e, e+1); a chain has no edge (m-1, 0).
  double edge_length(int r, int e) const {
    if (chain(r) && e == m_ - 1) return 0.0;
    return o_.node_node(nodes_[idx(r, e)], nodes_[idx(r, (e + 1) % m_)]);
  }

  // SOM-cc length of a chain: start, its goals in node order, then the fixed end (if any).
  double chain_route_length(int r) const {
    const RobotSpec& rs = fleet_[r];
    double len = 0;
    int prev = rs.start;
    for (int j = 0; j < m_; ++j) {
      const int c = node_city_[idx(r, j)];
      if (!is_goal(c)) continue;
      len += o_.city_distance(prev, c);
      prev = c;
    }
    if (!rs.open()) len += o_.city_distance(prev, rs.end);
    return len;
  }

  void refresh(int r) {
    double len = 0;
    if (P_.ring_length == RingLength::NodeNode) {
      for (int j = 0; j < m_; ++j) {
        edge_len_[idx(r, j)] = edge_length(r, j);
        len += edge_len_[idx(r, j)];
      }
    } else if (!stale_[r]) {
      // SOM-cc: the length depends only on the ring's node_city_ entries, and none changed since
      // the last computation, which would give the same sum in the same order.
      return;
    } else if (chain(r)) {
      len = chain_route_length(r);
    } else {
      int first = -1, prev = -1;
      for (int j = 0; j < m_; ++j) {
        const int c = node_city_[idx(r, j)];
        if (c < 0) continue;
        if (prev >= 0)
          len += o_.city_distance(prev, c);
        else
          first = c;
        prev = c;
      }
      if (first >= 0 && prev != first) len += o_.city_distance(prev, first);
    }
    ring_len_[r] = len;
    stale_[r] = 0;
  }

  const Oracle& o_;
  const SomParams& P_;
  const std::vector<RobotSpec>& fleet_;
  int k_, n_, m_ = 0;
  double scale_;
  std::mt19937_64 rng_;
  std::vector<Node> nodes_;
  std::vector<int> node_city_, city_node_, depot_node_;
  std::vector<double> inhibit_;  // +inf: node inhibited for this epoch (won a city), else 0
  std::vector<double> xs_, ys_;  // nodes_' coordinates, flat (winner search)
  std::vector<double> ring_len_;
  std::vector<char> stale_;  // SOM-cc: ring r's node_city_ changed since ring_len_[r] was computed
  std::vector<double> factor_;
  std::vector<double> edge_len_;  // SOM-nm: node-node length of ring edge (j, j+1)
  std::vector<double> f_table_;   // f(G, d) for d < neighbourhood * m at gain f_gain_
  double f_gain_ = -1;
  double gain_ = 0;
  std::vector<int> perm_;
  std::vector<double> s2_, e2_;  // winner search: squared lower keys and Euclidean distances
  std::vector<size_t> cand_;
};

}  // namespace

SolveResult solve(const Oracle& oracle, int k, double scale, double map_diagonal, const SomParams& params,
                  const StopCondition& stop, uint64_t seed, const EpochObserver& observer, const FleetInput& fleet_in) {
  const int goals = fleet_in.goals >= 0 ? fleet_in.goals : oracle.city_count() - 1;
  check_params(params, k, goals);
  const std::vector<RobotSpec> fleet = fleet_in.fleet ? *fleet_in.fleet : uniform_fleet(k);
  if (static_cast<int>(fleet.size()) != k) throw InputError(fmt::format("fleet has {} robots for k = {}", fleet.size(), k));
  check_ring_nodes(params, goals, fleet);
  Network net(oracle, fleet, goals, scale, map_diagonal, params, seed);
  SolveResult res;
  res.status = SolveStatus::IterationLimit;
  std::vector<std::vector<int>> last_tours;
  for (int e = 1; e <= params.max_epochs; ++e) {
    const std::optional<double> epoch_error = net.epoch(stop);
    if (!epoch_error) {
      // Interrupted inside epoch e: the last complete epoch's tours are the result; without one,
      // the sweep (every city is in a tour only after a complete epoch).
      res.status = SolveStatus::TimeLimit;
      if (e > 1) {
        res.tours = std::move(last_tours);
        repair_length_limits(oracle, scale, fleet, res.tours);
      } else {
        res.tours = sweep_tours(oracle, goals, fleet);
      }
      return res;
    }
    const double err = *epoch_error;
    last_tours = net.tours();  // O(k m), against the epoch's O(n k m)
    res.iterations = e;
    res.final_error = err;
    if (observer) observer(e, net.rings(), net.gain(), err);
    // Algorithm 1 prints "until error > delta"; §6 means: stop once error < delta.
    if (err < params.delta) {
      res.status = SolveStatus::Converged;
      break;
    }
    if (stop.expired() && e < params.max_epochs) {
      res.status = SolveStatus::TimeLimit;
      break;
    }
  }
  res.tours = std::move(last_tours);
  // Length limits: the learning knows none; the final tours are repaired (solver.hpp).
  repair_length_limits(oracle, scale, fleet, res.tours);
  return res;
}

}  // namespace polymtsp::solvers::som
