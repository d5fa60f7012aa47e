#pragma once
// The data every HGS step reads: the goals, the fleet, a cached distance matrix and the
// granular neighbour lists. Built once per run; `stop` is polled per matrix row.
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "polymtsp/paths/oracle.hpp"
#include "polymtsp/solvers/robot_spec.hpp"
#include "polymtsp/solvers/solver.hpp"

namespace polymtsp::solvers::hgs {

/// Distances between all oracle ids of a run (depot, goals, robot terminals) stored as float:
/// 4 bytes per pair, 144 MB at 6000 cities. The search only compares and sums them in double;
/// the plan's lengths are recomputed in double from the oracle by the facade (build_solution),
/// so rounding to float can only make the search rank two nearly equal routes wrongly, never
/// misreport a length. One extra id (open_end()) is at distance 0 from every id: the end of an
/// open route, so that open and closed routes share one formula.
///
/// The matrix rows and columns are laid out in Hilbert-curve order of the goals' positions, not
/// in id order: a move's distances join goals that are near each other, so with this layout they
/// share cache lines (at n = 3000 the float matrix is 36 MB, and the local search spent most of
/// its time waiting for distance loads in id order). Only the layout changes: d(a, b) returns the
/// same value, so plans are the same.
class Instance {
 public:
  /// Builds the matrix and the lists; nullopt when `stop` expires first. `granularity` >= 1.
  static std::optional<Instance> build(const paths::Oracle& oracle, double scale, int goals, std::vector<RobotSpec> fleet,
                                       int granularity, double penalty, const StopCondition& stop);

  /// Memory the matrix needs for `ids` oracle ids, MB.
  static double memory_mb(int ids);
  /// Refuses (InputError naming `user`, e.g. "HGS") a matrix for `ids` oracle ids above the
  /// project's memory limit, before anything is allocated. build() calls it for HGS.
  static void check_memory(int ids, std::string_view user);

  int goals() const { return goals_; }  ///< goals are ids 1..goals()
  int robots() const { return static_cast<int>(fleet_.size()); }
  const RobotSpec& robot(int r) const { return fleet_[static_cast<size_t>(r)]; }
  int start(int r) const { return fleet_[static_cast<size_t>(r)].start; }
  /// The end id of robot r's route: its fixed end, or open_end().
  int end(int r) const { return fleet_[static_cast<size_t>(r)].open() ? open_end() : fleet_[static_cast<size_t>(r)].end; }
  int open_end() const { return ids_ - 1; }

  double d(int a, int b) const {
    return dist_[static_cast<size_t>(slot_[static_cast<size_t>(a)]) * static_cast<size_t>(ids_) +
                 static_cast<size_t>(slot_[static_cast<size_t>(b)])];
  }

  /// Cost of robot r driving a route of `length` map units: its time (length x scale / speed, s)
  /// plus penalty x the time of the battery-limit excess. Nondecreasing in length.
  double cost(int r, double length) const {
    const size_t i = static_cast<size_t>(r);
    const double c = length * time_per_length_[i];
    return length <= limit_[i] ? c : c + penalty_ * (length - limit_[i]) * time_per_length_[i];
  }

  /// Whether a route of robot r of `length` map units is within its battery limit.
  bool within_limit(int r, double length) const { return length <= limit_[static_cast<size_t>(r)]; }

  /// The goals nearest to goal g (at most `granularity`), nearest first.
  const std::vector<int>& neighbours(int g) const { return neighbours_[static_cast<size_t>(g)]; }

  /// The goals whose neighbour lists hold goal g (the reverse lists), ascending.
  const std::vector<int>& listed_by(int g) const { return listed_by_[static_cast<size_t>(g)]; }

  /// A length the search treats as zero (rounding of sums of floats), map units scaled to time.
  double eps() const { return eps_; }

 private:
  Instance() = default;
  int goals_ = 0;
  int ids_ = 0;  ///< oracle ids + the open end
  double scale_ = 1;
  double penalty_ = 0;
  double eps_ = 0;
  std::vector<RobotSpec> fleet_;
  std::vector<double> time_per_length_;  ///< scale / speed per robot, s per map unit
  std::vector<double> limit_;            ///< max_length / scale per robot, map units (may be inf)
  std::vector<int> slot_;                ///< matrix row (and column) of each id
  std::vector<float> dist_;
  std::vector<std::vector<int>> neighbours_;
  std::vector<std::vector<int>> listed_by_;
};

}  // namespace polymtsp::solvers::hgs
