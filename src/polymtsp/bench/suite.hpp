#pragma once
// Experiment suites (JSON): problems x solvers x k x trials, each run with its own seed.
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "polymtsp/problem/fleet.hpp"

namespace polymtsp::bench {

struct ProblemSpec {
  std::string name;             ///< unique within the suite
  std::string path;             ///< map or instance file (absolute after loading)
  std::optional<double> range;  ///< sensing range (world units): cities from `polymtsp sense`
  std::string depot = "";       ///< "", "center", "X,Y" or "city:I" (empty: format default)
  /// Robot radius, world units, finite and >= 0. Left out of the suite: the file's ROBOT_RADIUS
  /// (0 if it has none), as `polymtsp solve` takes it. parse_suite_text resolves it once, so in a
  /// loaded suite it holds the radius the runs use (run lines, cell fingerprints, sensing).
  std::optional<double> robot_radius;
  std::string set;     ///< problem set for aggregate tables (e.g. "middle", "large")
  std::vector<int> k;  ///< overrides the suite's k list when non-empty
  /// The robots (docs/FLEET.md's fleet.json object, given inline as the entry's "fleet"; points in
  /// the file's map units, checked against the free space when the problem is loaded). None: the
  /// paper's fleet of k robots at the depot. With a fleet the problem's k is the fleet's size:
  /// parse_suite_text sets `k` to {size}, and an entry that also lists "k" is refused.
  std::optional<problem::Fleet> fleet;
  nlohmann::json fleet_json;         ///< the "fleet" object as written (null without one): fingerprints and run lines hold it
  std::optional<double> best_known;  ///< reference L (world units) for Euclidean instances, per k via best_known_csv
  uint64_t sensing_seed = 0;         ///< with range: seed of the sensor placement, sensing_seed(base_seed, name)
  /// With range: 16 hex digits hashing what decides the sensed cities (the map file's bytes,
  /// range, robot_radius, sensing_seed). Names the cached problem OUT/problems/NAME-KEY.txt and
  /// enters the cell fingerprints, so a cache or a recorded cell made otherwise is never reused.
  /// Set by parse_suite_text.
  std::string sensing_key;
};

struct SolverSpec {
  std::string name;                                  ///< label in tables (unique)
  std::string solver;                                ///< som-cc, som-nm, genius-fast, genius-quality
  nlohmann::json params = nlohmann::json::object();  ///< solver parameters (p, q, tmax, epochs, ring_refresh)
  std::vector<std::string> sets;                     ///< restrict to these problem sets (empty: all)
  std::optional<int> trials;                         ///< overrides the suite's trials
};

struct Suite {
  std::string name;
  std::string source;  ///< suite file path
  uint64_t base_seed = 1;
  int trials = 1;
  std::vector<int> k;
  double time_limit = 1e9;  ///< per run, seconds
  std::vector<ProblemSpec> problems;
  std::vector<SolverSpec> solvers;
  std::string best_known_csv;  ///< optional: instance,salesmen,best_known_max_tour,... (mtsp set)
};

/// One cell of the experiment.
struct RunSpec {
  int problem, solver, k, trial;
  uint64_t seed;
  std::string id() const;  ///< stable key "problem|solver|k|trial" (names, not indices)
  std::string key;         ///< filled by enumerate_runs
};

/// Parses and validates a suite file; relative paths are resolved against the suite's folder.
/// Throws InputError before anything runs: unknown solver or solver parameter (checked by
/// check_solver_params), missing file, k outside [1, 10^6] or listed twice, trials outside
/// [1, 10^6], more than 10^6 runs in all, a number where an integer is needed (3.0 is refused
/// too), non-finite or non-positive range/time_limit, duplicate names, problem or solver names
/// that are not safe as file names and run keys (letters, digits, . _ + -), a depot string that
/// is not center, X,Y or city:I, a solver `sets` name that no problem has, unknown keys. Reads
/// the file of a problem without robot_radius (for its ROBOT_RADIUS; a malformed file is refused
/// here) and of a sensed problem (for its sensing_key).
Suite load_suite(const std::string& path);
/// Same from text; `source` names it in messages, relative paths resolve against `base_dir`.
Suite parse_suite_text(const std::string& text, const std::string& source, const std::string& base_dir);

/// What decides a suite's runs and their results (seeds, problems, solvers, k, trials, time limit),
/// without folders: the same suite read from another checkout has the same identity.
nlohmann::json suite_identity(const Suite& s);
/// 16 hex digits hashing suite_identity: shards writing one folder at the same time must agree.
std::string suite_fingerprint(const Suite& s);
/// Per (problem, solver) cell with runs, keyed "problem|solver": 16 hex digits hashing what
/// decides the cell's results (problem and solver settings, base_seed, time_limit), not its k
/// list or trials. A folder may be resumed with a suite that adds cells, k or trials, never with
/// one that changes a recorded cell.
std::map<std::string, std::string> cell_fingerprints(const Suite& s);

/// The k values of problem p: its own list, else the suite's.
const std::vector<int>& problem_ks(const Suite& s, const ProblemSpec& p);
/// The suite's solvers that have runs on problem p: registry name and parameters (SolverSpec).
std::vector<std::pair<std::string, nlohmann::json>> problem_solvers(const Suite& s, const ProblemSpec& p);

/// All runs of the suite in a fixed order; seeds derived from base_seed and the run's names.
std::vector<RunSpec> enumerate_runs(const Suite& s);

/// Run seed: splitmix64 of base_seed mixed with an FNV-1a hash of the run key (portable).
uint64_t derive_seed(uint64_t base_seed, const std::string& key);

/// Seed of a sensed problem's sensor placement: derive_seed(base_seed, "sense|" + name). Not
/// base_seed itself, which the run seeds derive from too, so the cities and the runs on them do
/// not draw from correlated streams, and two problems sensed on one map get their own seeds.
uint64_t sensing_seed(uint64_t base_seed, const std::string& problem_name);

/// Parses "I/N" (1 <= I <= N); throws InputError.
std::pair<int, int> parse_shard(const std::string& text);

}  // namespace polymtsp::bench
