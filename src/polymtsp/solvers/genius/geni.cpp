#include "polymtsp/solvers/genius/geni.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>

namespace polymtsp::solvers::genius {

double tour_length(const DistanceMatrix& d, const Tour& t) {
  double s = 0;
  for (size_t i = 0; i < t.size(); ++i) s += d(t[i], t[(i + 1) % t.size()]);
  return t.size() < 2 ? 0.0 : s;
}

// A neighbourhood larger than the number of cities holds every city anyway, so p is clamped to
// [1, n]: the results are the same as for any larger p, and p + 1 never overflows (--p 2147483647).
int clamp_neighbourhood(int p, int n) { return std::clamp(p, 1, std::max(1, n)); }

Geni::Geni(const DistanceMatrix& d, int p, const StopCondition* stop) : d_(&d), p_(clamp_neighbourhood(p, d.size())) {
  const int n = d.size();
  neighbours_.resize(n);
  for (int i = 0; i < n; ++i) {
    if (stop && stop->expired()) {
      complete_ = false;
      return;
    }
    auto& nb = neighbours_[i];
    nb.resize(n - 1);
    int k = 0;
    for (int j = 0; j < n; ++j)
      if (j != i) nb[k++] = j;
    std::stable_sort(nb.begin(), nb.end(), [&](int a, int b) { return d(i, a) < d(i, b); });
  }
}

namespace {
// Positions of the members of `tour` (-1 for non-members) over a matrix of `size` nodes.
std::vector<int> positions_of(const Tour& tour, int size) {
  std::vector<int> pos(size, -1);
  for (int i = 0; i < static_cast<int>(tour.size()); ++i) pos[tour[i]] = i;
  return pos;
}
}  // namespace

TourIndex::TourIndex(const DistanceMatrix& d, const Tour& tour, int p) : tour_(tour), pos_(positions_of(tour, d.size())) {
  const int t = static_cast<int>(tour.size());
  near_.resize(t);
  std::vector<int> others;
  const int keep = std::min(clamp_neighbourhood(p, d.size()) + 1, t - 1);
  for (int i = 0; i < t; ++i) {
    others.clear();
    for (int j = 0; j < t; ++j)
      if (j != i) others.push_back(tour[j]);
    const int x = tour[i];
    auto closer = [&](int a, int b) { return d(x, a) < d(x, b) || (d(x, a) == d(x, b) && a < b); };
    if (keep < static_cast<int>(others.size())) std::nth_element(others.begin(), others.begin() + keep, others.end(), closer);
    others.resize(std::max(keep, 0));
    std::sort(others.begin(), others.end(), closer);
    near_[i] = others;
  }
}

TourIndex::TourIndex(const Geni& geni, const Tour& tour) {
  const DistanceMatrix& d = geni.distances();
  const int t = static_cast<int>(tour.size());
  const int keep = std::min(geni.p() + 1, t - 1);
  // The scan costs t^2 steps, the walk about keep * n (members spread over the n cities).
  if (static_cast<long long>(t) * t <= 4LL * std::max(keep, 1) * d.size()) {
    *this = TourIndex(d, tour, geni.p());
    return;
  }
  tour_ = tour;
  pos_ = positions_of(tour, d.size());
  near_.resize(t);
  for (int i = 0; i < t; ++i) {
    auto& out = near_[i];
    out.reserve(std::max(keep, 0));
    // The global list is ordered by (distance, id) like the scan's `closer` (stable sort of ids).
    for (int y : geni.neighbours(tour[i])) {
      if (static_cast<int>(out.size()) >= keep) break;
      if (pos_[y] >= 0) out.push_back(y);
    }
  }
}

void Geni::nearest_outside(const TourIndex& ix, int x, std::vector<int>& out) const {
  out.clear();
  for (int y : neighbours_[x]) {
    if (ix.pos(y) < 0) continue;
    out.push_back(y);
    if (static_cast<int>(out.size()) == p_) break;
  }
}

void Geni::nearest_member(const TourIndex& ix, int x, int skip, std::vector<int>& out) const {
  out.clear();
  for (int y : ix.near(x)) {
    if (y == skip) continue;
    out.push_back(y);
    if (static_cast<int>(out.size()) == p_) break;
  }
}

namespace {

// A tour seen in one orientation: o = +1 follows the sequence, o = -1 runs backwards.
struct View {
  const Tour& t;
  const std::vector<int>& pos;
  int o;
  int n() const { return static_cast<int>(t.size()); }
  int at(int i) const { return t[((i % n()) + n()) % n()]; }
  int succ(int x) const { return at(pos[x] + o); }
  int pred(int x) const { return at(pos[x] - o); }
  int off(int x, int from) const { return (((pos[x] - pos[from]) * o) % n() + n()) % n(); }  // steps from `from` to x
  // Vertices from a to b following the orientation, both included.
  void path(int a, int b, Tour& out) const {
    for (int x = a;; x = succ(x)) {
      out.push_back(x);
      if (x == b) break;
    }
  }
  void rpath(int a, int b, Tour& out) const {  // path(a, b) reversed: b ... a
    const size_t s = out.size();
    path(a, b, out);
    std::reverse(out.begin() + static_cast<long>(s), out.end());
  }
};

// The best move a search found: its length change, type (0 plain, 1 GENI Type I, 2 Type II),
// orientation o and the vertices defining it (meaning per type, see the builders below).
struct Best {
  double delta = std::numeric_limits<double>::infinity();
  int type = -1, o = 1, a = -1, b = -1, c = -1, e = -1;
};

// The tour after inserting v by move `best` of Geni::insert (a = vi, b = vj, c = vk; for Type II
// e = the predecessor of vl in the move's orientation). Split from the search so the search reads
// as the enumeration of the paper's moves. O(t).
Tour inserted_tour(const Tour& tour, const std::vector<int>& pos, const Best& best, int v) {
  const View w{tour, pos, best.o};
  Tour r;
  r.reserve(tour.size() + 1);
  const int vi = best.a, vj = best.b, vk = best.c;
  if (best.type == 0) {
    r.push_back(vi);
    r.push_back(v);
    if (w.succ(vi) != vi) w.path(w.succ(vi), w.pred(vi), r);
  } else if (best.type == 1) {
    // vi v | vj ... vi+1 | vk ... vj+1 | vk+1 ... vi-1
    r.push_back(vi);
    r.push_back(v);
    w.rpath(w.succ(vi), vj, r);
    w.rpath(w.succ(vj), vk, r);
    if (w.succ(vk) != vi) w.path(w.succ(vk), w.pred(vi), r);
  } else {
    // vi v | vj ... vl | vj+1 ... vk-1 | vl-1 ... vi+1 | vk ... vi-1
    const int pl = best.e, vl = w.succ(pl);
    r.push_back(vi);
    r.push_back(v);
    w.rpath(vl, vj, r);
    w.path(w.succ(vj), w.pred(vk), r);
    w.rpath(w.succ(vi), pl, r);
    w.path(vk, w.pred(vi), r);
  }
  return r;
}

// The tour after removing tour[at] by move `best` of Geni::remove (a = vj, b = vk, c = vl). O(t).
Tour removed_tour(const Tour& tour, const std::vector<int>& pos, const Best& best, int at) {
  const View w{tour, pos, best.o};
  const int vi = tour[at];
  const int a = w.pred(vi), b = w.succ(vi);
  Tour r;
  r.reserve(tour.size());
  if (best.type == 0) {
    w.path(b, a, r);
  } else if (best.type == 1) {
    const int vj = best.a, vk = best.b;
    // vk ... b | vj ... vk+1 | vj+1 ... a
    w.rpath(b, vk, r);
    w.rpath(w.succ(vk), vj, r);
    w.path(w.succ(vj), a, r);
  } else {
    const int vj = best.a, vk = best.b, vl = best.c;
    // vk ... vl+1 | vj-1 ... b | vj ... vl | vk+1 ... a
    w.rpath(w.succ(vl), vk, r);
    w.rpath(b, w.pred(vj), r);
    w.path(vj, vl, r);
    w.path(w.succ(vk), a, r);
  }
  return r;
}

}  // namespace

double Geni::insert(const Tour& tour, int v, Tour* out) const { return insert(TourIndex(*this, tour), v, out); }

double Geni::remove(const Tour& tour, int at, Tour* out) const { return remove(TourIndex(*this, tour), at, out); }

double Geni::insert(const TourIndex& ix, int v, Tour* out) const {
  const DistanceMatrix& d = *d_;
  const Tour& tour = ix.tour();
  const std::vector<int>& pos = ix.positions();
  const int t = static_cast<int>(tour.size());
  if (t <= 1) {
    if (out) {
      *out = tour;
      out->push_back(v);
    }
    return t == 0 ? 0.0 : 2 * d(tour[0], v);
  }
  std::vector<int> Nv, Ni, Nj;
  struct LTerm {
    int pl;
    double gl;
  };
  std::vector<LTerm> ls;
  double min_k[2] = {INFINITY, INFINITY};
  nearest_outside(ix, v, Nv);
  Best best;
  for (int o : {1, -1}) {
    const View w{tour, pos, o};
    for (int vi : Nv) {
      const int si = w.succ(vi);
      // Standard insertion between vi and its successor.
      const double plain = d(vi, v) + d(v, si) - d(vi, si);
      if (plain < best.delta) best = {plain, 0, o, vi, -1, -1, -1};
      if (t < 4) continue;
      nearest_member(ix, si, -1, Ni);
      min_k[o > 0] = INFINITY;
      for (int vk : Ni) min_k[o > 0] = std::min(min_k[o > 0], d(si, vk) - d(w.pred(vk), vk));
      for (int vj : Nv) {
        if (vj == vi) continue;
        const int sj = w.succ(vj);
        const int offj = w.off(vj, vi);
        const double base = d(vi, v) + d(v, vj) - d(vi, si) - d(vj, sj);
        // Type I: vk in N(si) on the path vj -> vi (strictly after vj, before vi).
        for (int vk : Ni) {
          const int offk = w.off(vk, vi);
          if (offk <= offj) continue;
          const int sk = w.succ(vk);
          const double delta = base - d(vk, sk) + d(si, vk) + d(sj, sk);
          if (delta < best.delta) best = {delta, 1, o, vi, vj, vk, -1};
        }
        // Type II: vk in N(si) with offj + 2 <= off(vk) (vk != vj, vj+1, vi);
        //          vl in N(sj) with 2 <= off(vl) <= offj (vl != vi, vi+1).
        // delta = base + [d(si,vk) - d(pk,vk)] + [d(vl,sj) - d(pl,vl)] + d(pk,pl), d >= 0, so the
        // two bracketed minima bound it from below: whole (vj) or (vk) blocks are skipped when the
        // bound cannot beat the best move found (same result as the full enumeration).
        nearest_member(ix, sj, -1, Nj);
        ls.clear();
        double min_l = INFINITY;
        for (int vl : Nj) {
          const int offl = w.off(vl, vi);
          if (offl < 2 || offl > offj) continue;
          const int pl = w.pred(vl);
          const double gl = d(vl, sj) - d(pl, vl);
          ls.push_back({pl, gl});
          min_l = std::min(min_l, gl);
        }
        if (ls.empty() || base + min_k[o > 0] + min_l >= best.delta) continue;
        for (int vk : Ni) {
          const int offk = w.off(vk, vi);
          if (offk < offj + 2) continue;
          const int pk = w.pred(vk);
          const double bk = base - d(pk, vk) + d(si, vk);
          if (bk + min_l >= best.delta) continue;
          for (const auto& [pl, gl] : ls) {
            const double delta = bk + gl + d(pk, pl);
            // e: the predecessor of vl (vl = its successor in the move's orientation).
            if (delta < best.delta) best = {delta, 2, o, vi, vj, vk, pl};
          }
        }
      }
    }
  }
  if (out) *out = inserted_tour(tour, pos, best, v);
  return best.delta;
}

double Geni::remove(const TourIndex& ix, int at, Tour* out) const {
  const DistanceMatrix& d = *d_;
  const Tour& tour = ix.tour();
  const std::vector<int>& pos = ix.positions();
  const int t = static_cast<int>(tour.size());
  const int vi = tour[at];
  if (t <= 3) {
    const double before = tour_length(d, tour);
    Tour r = tour;
    r.erase(r.begin() + at);
    const double delta = tour_length(d, r) - before;
    if (out) *out = std::move(r);
    return delta;
  }
  std::vector<int> Na, Nb, Nk;
  Best best;
  for (int o : {1, -1}) {
    const View w{tour, pos, o};
    const int a = w.pred(vi), b = w.succ(vi);
    const double base = -d(a, vi) - d(vi, b);
    const double plain = base + d(a, b);
    if (plain < best.delta) best = {plain, 0, o, -1, -1, -1, -1};
    if (t < 5) continue;
    nearest_member(ix, b, vi, Nb);
    nearest_member(ix, a, vi, Na);
    for (int vj : Nb) {
      const int offj = w.off(vj, vi);
      if (offj < 2 || offj > t - 2) continue;  // vj on b ... vi-2 so that vj+1 != vi
      const int sj = w.succ(vj), pj = w.pred(vj);
      // Type I: vk in N(a) on the path b ... vj-1.
      for (int vk : Na) {
        const int offk = w.off(vk, vi);
        if (offk < 1 || offk > offj - 1) continue;
        const int sk = w.succ(vk);
        const double delta = base - d(vk, sk) - d(vj, sj) + d(a, vk) + d(b, vj) + d(sk, sj);
        if (delta < best.delta) best = {delta, 1, o, vj, vk, -1, -1};
      }
      // Type II: vk in N(a) on vj+1 ... vi-2; vl in N(vk+1) on vj ... vk-1.
      for (int vk : Na) {
        const int offk = w.off(vk, vi);
        if (offk < offj + 1 || offk > t - 2) continue;
        const int sk = w.succ(vk);
        const double bk = base - d(pj, vj) - d(vk, sk) + d(a, vk) + d(b, vj);
        nearest_member(ix, sk, vi, Nk);
        for (int vl : Nk) {
          const int offl = w.off(vl, vi);
          if (offl < offj || offl > offk - 1) continue;
          const int sl = w.succ(vl);
          const double delta = bk - d(vl, sl) + d(sl, pj) + d(vl, sk);
          if (delta < best.delta) best = {delta, 2, o, vj, vk, vl, -1};
        }
      }
    }
  }
  if (out) *out = removed_tour(tour, pos, best, at);
  return best.delta;
}

double Geni::unstring_string(Tour& tour, const StopCondition* stop) const {
  double len = tour_length(*d_, tour);
  if (tour.size() < 4) return len;
  // Relative tolerance: accept only improvements above rounding noise, so the loop terminates
  // (relative to the tour alone: an absolute floor would refuse every move on a tiny map).
  const double eps = 1e-12;
  Tour removed, reinserted;
  for (bool improved = true; improved;) {
    improved = false;
    const Tour order = tour;
    auto ix = std::make_unique<TourIndex>(*this, tour);
    for (int x : order) {
      if (stop && stop->expired()) return len;
      const int at = ix->pos(x);
      const double dr = remove(*ix, at, &removed);
      const double di = insert(TourIndex(*this, removed), x, &reinserted);
      if (dr + di < -eps * len) {
        tour.swap(reinserted);
        len = tour_length(*d_, tour);
        ix = std::make_unique<TourIndex>(*this, tour);
        improved = true;
      }
    }
  }
  return len;
}

}  // namespace polymtsp::solvers::genius
