#pragma once
// The solver registry: every solver with its name, a one-line description, a typed parameter
// schema and one entry function of one shape. `polymtsp solve`, the bench runner, the facade
// (polymtsp/plan.hpp) and `polymtsp solvers` all read this table; nothing else knows solver names.
// A new solver is one folder under solvers/ with a describe function, plus one row in
// registry.cpp (the contract test then runs it).
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "polymtsp/paths/oracle.hpp"
#include "polymtsp/solvers/robot_spec.hpp"
#include "polymtsp/solvers/solver.hpp"

namespace polymtsp::solvers {

enum class ParamType {
  Integer,  ///< a JSON integer (3.0, true and "3" are refused) in [min, max]
  Real,     ///< a finite JSON number in [min, max]
  Choice,   ///< one of `choices` (a JSON string)
};

/// One parameter of a solver. Keys are the names in suites and plan.json ("ring_refresh"); the
/// command line spells them as flags with dashes ("--ring-refresh").
struct ParamSpec {
  std::string key;
  ParamType type = ParamType::Integer;
  double min = 0;  ///< inclusive lower limit (Integer, Real)
  double max = 0;  ///< inclusive upper limit (Integer, Real)
  nlohmann::json default_value;
  std::string unit;                  ///< e.g. "epochs", "iterations"; "" for pure numbers
  std::string help;                  ///< one line
  std::vector<std::string> choices;  ///< for Choice, in the order help lists them
};

/// The complete parameter values of one run: every key of the solver's schema, the given value
/// or its default, checked against the schema (resolve_params). Immutable.
class ParamValues {
 public:
  int integer(const std::string& key) const;
  double real(const std::string& key) const;
  const std::string& choice(const std::string& key) const;
  /// All values as a JSON object (plan metadata, run lines).
  const nlohmann::json& json() const { return values_; }

 private:
  friend ParamValues resolve_params(const struct SolverInfo& solver, const nlohmann::json& given);
  const nlohmann::json& at(const std::string& key) const;
  nlohmann::json values_ = nlohmann::json::object();
};

/// What a solver's observer is told after each of its iterations (SOM: each learning epoch).
struct Snapshot {
  int iteration = 0;
  double elapsed_s = 0;  ///< since the run's clock started (see StopCondition)
  /// Ring nodes per robot (map units) for solvers with SolverInfo::reports_rings, else null.
  const std::vector<std::vector<paths::Node>>* rings = nullptr;
  double gain = 0;   ///< SOM: gain G of the epoch
  double error = 0;  ///< SOM: the epoch's error (world units)
  /// Search solvers (hgs): objective of the best plan so far within every battery limit, the
  /// longest route time (s; the longest length for a uniform fleet); < 0 when there is none.
  double best = -1;
};
using Observer = std::function<void(const Snapshot&)>;

/// Everything a solver sees of a run: one shape for all solvers.
struct SolverContext {
  const paths::Oracle& oracle;  ///< oracle city 0 is the depot; distances in map units
  double scale = 1;             ///< world units per map unit
  double diagonal = 1;          ///< bounding-box diagonal of the map (or of the cities), map units, > 0
  int robots = 1;               ///< k, 1 <= k <= number of cities (checked before the solver runs)
  uint64_t seed = 1;
  const StopCondition& stop;  ///< the run's clock and wall-clock budget
  const Observer& observer;   ///< may be empty
  /// Goals to visit: oracle ids 1..goals (robot_spec.hpp); -1: every city but the depot
  /// (1..oracle.city_count()-1). Use goal_count(ctx).
  int goals = -1;
  /// One entry per robot (size == robots); null: uniform_fleet(robots). Use fleet_of(ctx).
  const std::vector<RobotSpec>* fleet = nullptr;
};

/// The goals of a run: oracle ids 1..goal_count(ctx).
int goal_count(const SolverContext& ctx);

/// The run's fleet: *ctx.fleet, or uniform_fleet(ctx.robots).
std::vector<RobotSpec> fleet_of(const SolverContext& ctx);

struct SolverInfo {
  std::string name;
  std::string description;  ///< one line
  std::vector<ParamSpec> params;
  bool reports_rings = false;  ///< the observer gets ring nodes (pictures per epoch: --frames)
  std::function<SolveResult(const SolverContext&, const ParamValues&)> solve;
  /// Whether a run with these parameters on this many goals asks the oracle's node queries
  /// (make_node, node_city, move_toward_city, node_node: paper §4.3, §4.4), not only city
  /// distances and paths; empty: never. Callers building the problem for a set of solvers pass
  /// whether any of them does (ProblemOptions::node_queries), so large maps keep only the fields
  /// those solvers read.
  std::function<bool(const ParamValues&, int goals)> node_queries;
  /// node_queries(values, goals), false when it is empty: the one reading of that field.
  bool asks_node_queries(const ParamValues& values, int goals) const { return node_queries && node_queries(values, goals); }
};

/// Always asks node queries (the SOM family's SolverInfo::node_queries).
bool always_node_queries(const ParamValues&, int goals);

/// Whether any of the runs (solver name, its parameters as given in a suite or on the command
/// line) asks node queries on `goals` goals (SolverInfo::node_queries). Throws InputError as
/// find_solver and resolve_params.
bool any_node_queries(const std::vector<std::pair<std::string, nlohmann::json>>& runs, int goals);

/// Every solver, in the order `polymtsp solvers` lists them.
const std::vector<SolverInfo>& registry();

/// The solver called `name`. Throws InputError "unknown solver 'x' (available: a, b, ...)".
const SolverInfo& find_solver(const std::string& name);

/// "som-cc, som-nm, ..." (for messages).
std::string solver_names();

/// The parameter of `solver` with this key, or null.
const ParamSpec* find_param(const SolverInfo& solver, const std::string& key);

/// Checks `given` (a JSON object) against the solver's schema and fills in the defaults. Throws
/// InputError naming the field: "parameters of solver X must be a JSON object", "parameter 'p'
/// does not apply to solver som-cc", "solver parameter p must be an integer in [1, 2147483647],
/// got 1e+300", "unknown ring_refresh \"x\" (presentation or epoch)".
ParamValues resolve_params(const SolverInfo& solver, const nlohmann::json& given);

/// The whole registry as JSON: [{name, description, reports_rings, params: [{key, type, min,
/// max, default, unit, help, choices}]}] (`polymtsp solvers --json`).
nlohmann::json registry_json();

}  // namespace polymtsp::solvers
