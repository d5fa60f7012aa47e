#pragma once
// GENI generalised insertion and US unstringing/stringing (Gendreau, Hertz & Laporte 1992),
// the building blocks of GENIUS (paper §4.1). Tours are cyclic sequences of city ids over a
// symmetric distance matrix; orientation does not matter.
#include <cstddef>
#include <vector>

#include "polymtsp/solvers/solver.hpp"

namespace polymtsp::solvers::genius {

/// Dense symmetric distance matrix, row-major (map units).
class DistanceMatrix {
 public:
  DistanceMatrix(int n, std::vector<double> d) : n_(n), d_(std::move(d)) {}
  int size() const { return n_; }
  double operator()(int i, int j) const { return d_[static_cast<size_t>(i) * n_ + j]; }

 private:
  int n_;
  std::vector<double> d_;
};

using Tour = std::vector<int>;

/// Length of a closed tour. O(t).
double tour_length(const DistanceMatrix& d, const Tour& t);

/// Neighbourhood size p clamped to [1, n] (see Geni).
int clamp_neighbourhood(int p, int n);

/// A tour with its positions and, for every member, its p + 1 nearest other members (so a list
/// with one member excluded still holds p; p clamped as in Geni). Build once per tour version: O(t^2).
class Geni;

class TourIndex {
 public:
  TourIndex(const DistanceMatrix& d, const Tour& tour, int p);
  /// The same index (identical lists: order by distance, ties by city id), built from GENI's
  /// global neighbour lists when that is cheaper than the O(t^2) scan: walking each member's list
  /// until p + 1 members are found costs about (p + 1) n / t steps per member for spread tours.
  /// Keeps single GENI steps short at n = 1000-6000, so a time limit is polled often enough.
  TourIndex(const Geni& geni, const Tour& tour);
  const Tour& tour() const { return tour_; }
  int pos(int city) const { return pos_[city]; }  ///< -1 if not in the tour
  const std::vector<int>& near(int city) const { return near_[pos_[city]]; }
  const std::vector<int>& positions() const { return pos_; }

 private:
  Tour tour_;
  std::vector<int> pos_;
  std::vector<std::vector<int>> near_;
};

class Geni {
 public:
  /// p: neighbourhood size (p nearest tour vertices considered), clamped to [1, n] (n = matrix
  /// size; a larger p changes nothing). Neighbour lists O(n^2 log n).
  /// With `stop`: when it expires during the O(n^2 log n) list build, the build ends early and
  /// complete() is false (the object must then not be used).
  Geni(const DistanceMatrix& d, int p, const StopCondition* stop = nullptr);
  bool complete() const { return complete_; }

  /// Best insertion of v into `tour` (v not in it): standard insertion and GENI Type I / II in
  /// both orientations. Returns the length increase; writes the new tour to `out` if non-null.
  /// O(p^4) evaluations + O(t) to find neighbours and build the result.
  double insert(const Tour& tour, int v, Tour* out) const;
  double insert(const TourIndex& index, int v, Tour* out) const;

  /// Best removal of tour[pos]: plain removal and unstringing Type I / II in both orientations.
  /// Returns the length change (<= 0 typically); writes the new tour to `out` if non-null. O(p^3).
  double remove(const Tour& tour, int pos, Tour* out) const;
  double remove(const TourIndex& index, int pos, Tour* out) const;

  /// US post-optimisation: remove each vertex by unstringing and re-insert it by GENI, keeping
  /// improvements, until a full pass over the tour improves nothing or `stop` expires (polled
  /// per vertex; the tour is complete after every step). Returns the new length.
  double unstring_string(Tour& tour, const StopCondition* stop = nullptr) const;

  const DistanceMatrix& distances() const { return *d_; }
  int p() const { return p_; }
  /// All other cities by increasing distance (ties by id) from `city`.
  const std::vector<int>& neighbours(int city) const { return neighbours_[city]; }

 private:
  // The p members of the tour nearest to the non-member x, from the global neighbour lists.
  void nearest_outside(const TourIndex& ix, int x, std::vector<int>& out) const;
  // The p members nearest to member x, excluding `skip`.
  void nearest_member(const TourIndex& ix, int x, int skip, std::vector<int>& out) const;
  const DistanceMatrix* d_;
  int p_;
  std::vector<std::vector<int>> neighbours_;  // all other cities by increasing distance
  bool complete_ = true;
};

}  // namespace polymtsp::solvers::genius
