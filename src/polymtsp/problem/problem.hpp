#pragma once
// A planning problem: the free space W (or none, for Euclidean instances), the cities in input
// order and the depot. Built and validated once; immutable afterwards.
//
// Reading files is io's (io::load_problem); a Problem is built from a ProblemInput, or from
// polygons and points in memory (from_polygon, from_points).
//
// Oracle indexing: solvers see "oracle cities" 0..m-1 where 0 is always the depot, 1..goals are
// the input cities other than the depot, in input order, and goals+1..m-1 are the fleet's
// terminals: each distinct robot start or fixed end that is not the depot (issue 14; none
// without a fleet, so m = goals + 1). input_index() and oracle_index() map between input cities
// and oracle cities.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "polymtsp/geometry/bounding_box.hpp"
#include "polymtsp/mesh/environment.hpp"
#include "polymtsp/paths/geodesic_oracle.hpp"
#include "polymtsp/paths/oracle.hpp"
#include "polymtsp/problem/fleet.hpp"
#include "polymtsp/problem/problem_input.hpp"
#include "polymtsp/solvers/robot_spec.hpp"

namespace polymtsp::problem {

using geometry::Point;

enum class DepotRule {
  Default,    ///< Euclidean instances: the first city; maps: Center
  Center,     ///< maps: center_depot (paper §6); Euclidean instances: the cities' centroid (mean); added as an extra city
  Point,      ///< an explicit point (map units), added as an extra city
  InputCity,  ///< one of the input cities (0-based index)
};

struct ProblemOptions {
  std::optional<double> robot_radius;  ///< world units, >= 0; inflates obstacles (default: the input's, e.g. ROBOT_RADIUS, or 0)
  std::optional<double> scale;         ///< world units per map unit (> 0); overrides the input's (default 1)
  DepotRule depot = DepotRule::Default;  ///< how the depot is chosen
  Point depot_point{};                   ///< for DepotRule::Point (map units, the input's own coordinates)
  int depot_city = 0;                    ///< for DepotRule::InputCity (0-based)
  int threads = 0;                       ///< preprocessing threads (0 = all cores)
  /// Whether the solvers to run ask the oracle's node queries (SolverInfo::node_queries: the SOM
  /// family, hgs when it seeds with SOM), called with the goal count once the cities are known;
  /// empty: yes. false lets a map whose exact fields pass paths::kExactFieldBytes store no vertex
  /// values (paths::FieldLayout::Paths: 4 bytes less per city x map vertex); node queries then
  /// still answer exactly, re-summing predecessor chains, but slowly. Maps below that bound get
  /// the same Exact fields either way.
  std::function<bool(int goals)> node_queries;
  /// Bytes (>= 0): the largest Exact distance fields; a map whose Exact fields need more gets the
  /// Compact layout, or Paths when node_queries answers false (paths::field_layout). The default
  /// is a constant, so plans do not depend on the machine; a caller short of memory lowers it.
  /// (A map with a node of 65 534 or more reflex in-neighbours keeps Exact fields whatever the
  /// limit: paths::field_layout.)
  double exact_field_limit = paths::kExactFieldBytes;
  paths::ProgressFn progress;  ///< preprocessing progress (empty: none); see GeodesicOracle
  /// The robots' starts, ends, limits and speeds (checked with check_fleet, then every start
  /// and fixed end must lie in the depot's free-space component). None: k robots at the depot,
  /// closed tours, speed 1, no limit, for whatever k the plan asks (the paper's fleet).
  std::optional<Fleet> fleet;
};

/// Parses "center", "X,Y" or "city:I" (throws InputError with the bad text).
void parse_depot(const std::string& text, ProblemOptions& opt);

class Problem {
 public:
  /// Validates `input`, inflates its map by the robot radius (free_space), picks the free-space
  /// component of the depot, checks every city and builds the distance oracle. Throws InputError
  /// naming the defect (and the city: city_name). Coordinates of `input` are relative to
  /// input.origin; the Problem keeps that local frame (depot(), oracle_points(), paths): add
  /// origin() for the input's own. Files: io::load_problem.
  static Problem from_input(ProblemInput input, const ProblemOptions& opt);
  /// A map in memory: `border` the outer ring, `holes` the obstacles, `cities` the goals (map
  /// units, any magnitude: far-off coordinates get the same local frame as a file with them,
  /// geometry::to_local_frame; rings closed implicitly, any orientation). Scale and robot radius
  /// from `opt` (defaults 1 and 0); depot as for a map file (default: the center depot, paper
  /// §6). The same Problem as io::load_problem of a file holding the same polygon and cities.
  /// Messages name the fields: "invalid map: holes[1] intersects itself", "cities[5] at (x, y)
  /// is inside an obstacle ...", "cities: empty".
  static Problem from_polygon(const std::vector<Point>& border, const std::vector<std::vector<Point>>& holes,
                              const std::vector<Point>& cities, const ProblemOptions& opt = {});
  /// A Euclidean instance (no obstacles): real Euclidean distances between `cities` (map units);
  /// depot as for an instance file (default: cities[0]). Messages name the fields as from_polygon.
  static Problem from_points(const std::vector<Point>& cities, const ProblemOptions& opt = {});

  Problem(Problem&&) noexcept;
  Problem& operator=(Problem&&) noexcept;
  ~Problem();

  /// What the Problem was built from, with ProblemOptions::scale applied (its robot_radius is the
  /// input's default; robot_radius() is the one used).
  const ProblemInput& input() const { return input_; }
  /// Input coordinates = local coordinates + origin() (geometry::to_local_frame).
  Point origin() const { return input_.origin; }
  bool has_map() const { return env_ != nullptr; }
  const mesh::Environment* environment() const { return env_.get(); }
  /// The map before inflation (null without a map): the validator checks plans against it.
  const geometry::Domain* original_domain() const { return original_.get(); }
  /// Robot radius in world units (0 without a map).
  double robot_radius() const { return robot_radius_; }
  double scale() const { return scale_; }
  const std::vector<Point>& input_cities() const { return input_.cities; }
  Point depot() const { return depot_; }
  bool depot_is_input_city() const { return depot_input_ >= 0; }
  int depot_input_index() const { return depot_input_; }
  /// Number of oracle cities (depot + goals + terminals).
  int size() const { return static_cast<int>(points_.size()); }
  /// Number of goals to visit: oracle ids 1..goal_count() (the input cities but the depot).
  int goal_count() const { return goals_; }
  /// True when ProblemOptions::fleet was given.
  bool has_fleet() const { return !fleet_.empty(); }
  /// The given fleet resolved to oracle ids (empty without one): RobotSpec::start / end are 0
  /// (the depot) or ids above goal_count(); max_length in world units.
  const std::vector<solvers::RobotSpec>& fleet() const { return fleet_; }
  /// The fleet of a plan with k robots: fleet() when given (then k must equal its size; throws
  /// InputError "robots K does not match the fleet's N robots"), else solvers::uniform_fleet(k).
  std::vector<solvers::RobotSpec> robot_specs(int k) const;
  /// Robot r's name from the fleet, or "" (no name, no fleet).
  std::string robot_name(int r) const;
  /// How messages name robot r (0-based): "robot 3" (1-based, as pictures number them), with its
  /// name when it has one: "robot 3 (alpha)".
  std::string robot_label(int r) const;
  /// True when the plan's fleet differs from the paper's (robot_specs(k) not solvers::is_uniform,
  /// or a robot has a name): plan.json then records it (format version 3).
  bool fleet_is_special() const;
  const std::vector<Point>& oracle_points() const { return points_; }
  /// Input city (0-based) of an oracle city; -1 for an added depot (oracle city 0) and for terminals.
  int input_index(int oracle_city) const { return input_index_[oracle_city]; }
  /// Oracle city of input city i (0-based, < input_cities().size()); 0 for the depot city.
  int oracle_index(int input_city) const { return oracle_index_[input_city]; }
  const paths::Oracle& oracle() const { return *oracle_; }
  int components() const { return components_; }
  double preprocessing_seconds() const { return prep_seconds_; }
  /// The instance's name, else the stem of its file name (empty for an in-memory input).
  std::string name() const;
  /// Bounding box (map units, local frame) of the free space W the robots move in (after
  /// inflation), or of the oracle points (cities and depot) without a map.
  geometry::BoundingBox extent() const;
  /// Length of extent()'s diagonal (map units); at least 1e-9 without a map, so a Euclidean
  /// instance whose points coincide still has a size (SOM sizes its initial rings by it).
  double diagonal() const;

 private:
  Problem() = default;
  ProblemInput input_;
  std::unique_ptr<mesh::Environment> env_;
  std::unique_ptr<geometry::Domain> original_;
  std::unique_ptr<paths::Oracle> oracle_;
  std::vector<Point> points_;
  std::vector<int> input_index_;
  std::vector<int> oracle_index_;
  int goals_ = 0;
  std::vector<solvers::RobotSpec> fleet_;
  std::vector<std::string> robot_names_;
  Point depot_{};
  int depot_input_ = -1;
  double scale_ = 1.0;
  double robot_radius_ = 0;
  int components_ = 1;
  double prep_seconds_ = 0;
};

/// Memory budget for one problem's distance structures: POLYMTSP_MEMORY_LIMIT_MB (megabytes, a
/// positive finite number; anything else is refused with InputError naming the variable, not
/// ignored), else (unset or empty) half of the physical memory.
double memory_limit_mb();

/// A memory figure for messages: whole MB from 100 MB on, else 3 significant digits ("1.38"; a
/// 1.38 MB need then no longer reads "about 1 MB" against a limit of 1 MB).
std::string format_megabytes(double mb);
/// x in 6 significant digits, or as many more as tell it apart from `other` (up to the shortest
/// exact form), for messages that compare two values: "route 19.3137085 exceeds its max_length
/// 19.3137084", not "19.3137 exceeds 19.3137".
std::string format_apart(double x, double other);

/// "above the limit of L MB (set POLYMTSP_MEMORY_LIMIT_MB to change it)": the end of every
/// memory refusal.
std::string over_memory_limit(double limit_mb);

/// Wanted clearance of the center depot: its distance to the nearest wall (obstacle or border
/// edge of W), as a fraction of W's bounding-box diagonal (issue 11: a depot 1e-7 from a wall).
inline constexpr double kDepotClearance = 0.005;
/// How far beyond the paper's point (the point of W nearest the centroid) the depot may move to
/// find that clearance, as a fraction of the diagonal.
inline constexpr double kDepotReach = 0.1;
/// Halvings of the wanted clearance tried when no point nearby has it.
inline constexpr int kDepotClearanceHalvings = 10;

/// The center depot: the paper's rule (§6), the free-space point nearest the centroid of W, kept
/// off the walls. p0 = the centroid when strictly inside W, else the nearest point of W (by
/// projection on the convex cells' edges, stepped strictly inside). If p0's clearance is below
/// kDepotClearance x diagonal, the depot is the point nearest the centroid whose clearance is at
/// least that (found on W eroded by it), else half, a quarter, ... of it (kDepotClearanceHalvings
/// times), among points within kDepotReach x diagonal beyond |p0 - centroid|; p0 if none is.
/// O(v log v) per tried clearance (a GEOS buffer); deterministic.
Point center_depot(const mesh::Environment& env);

/// A stated fleet must not outnumber the goals (every robot's route is planned with at least one
/// goal by the solvers, as for k <= n). Throws InputError "the fleet has 3 robots, more than the 2
/// goals ..."; a no-op without a fleet.
void check_fleet_fits(const Problem& pr);

}  // namespace polymtsp::problem
