#pragma once
// The planning facade: one call from a Problem to a checked plan. `polymtsp solve`, the bench
// runner and library users (polymtsp/polymtsp.hpp) all plan through it.
//
//   polymtsp::PlanRequest req;
//   req.robots = 3;
//   req.solver = "hgs";             // a name from polymtsp::solvers::registry() (hgs is the default)
//   polymtsp::Plan p = polymtsp::plan(problem, req);
//   p.max_length, p.tours[i].cities / .length / .path
//
// Time: the run's clock starts when plan() is entered, i.e. after the Problem and its distance
// structures exist (their cost is Problem::preprocessing_seconds()). `time_limit` is measured on
// that clock, and Plan::time_s is the time from entry until the solution's tours, lengths and
// paths are built: solving plus path reconstruction, not validation nor the lower bound
// (check_s). plan.json's `time_s` and the bench's runs.jsonl `time_s` are this number.
#include <atomic>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/problem/plan_json.hpp"
#include "polymtsp/problem/problem.hpp"
#include "polymtsp/problem/solution.hpp"
#include "polymtsp/solvers/registry.hpp"

namespace polymtsp {

using problem::Problem;
using problem::ProblemOptions;

struct PlanRequest {
  /// k, 1 <= k <= number of goals. With a fleet (ProblemOptions::fleet) k must be its size; 0
  /// stands for that size.
  int robots = 1;
  /// A registry name (solvers::solver_names()). The default solver of the library, the CLI's
  /// `solve` and the Python module (one home): hgs, the hybrid genetic search, since it met issue
  /// 15's targets (docs/RESULTS.md); the paper's SOM-cc is `som-cc`.
  std::string solver = "hgs";
  uint64_t seed = 1;                                 ///< same problem, request and seed: same plan (without a time limit)
  std::optional<double> time_limit;                  ///< seconds on the run's clock (> 0, finite); none: the solver's own rule
  nlohmann::json params = nlohmann::json::object();  ///< solver parameters by key (solvers::ParamSpec), others default
  solvers::Observer observer;                        ///< called after each solver iteration (may be empty)
  /// Optional, owned by the caller: setting it (from any thread) stops the solver at its next
  /// check, as an expired time limit does (status time_limit); the plan is still complete.
  const std::atomic<bool>* cancel = nullptr;
};

struct Plan {
  std::string solver;
  uint64_t seed = 0;
  int robots = 0;
  nlohmann::json params;  ///< every parameter value used, defaults included
  double max_length = 0;  ///< L: the longest tour, world units
  double max_time = 0;    ///< the objective: the longest route time, seconds (== L when every speed is 1)
  /// False when a route is longer than its robot's max_length (validation.status is then
  /// OverLengthLimit and over_limit says by how much); the plan is still complete and written.
  bool feasible = true;
  std::string over_limit;  ///< problem::over_limit_message when not feasible, else ""
  /// The robots as planned: Problem::robot_specs(robots) (oracle ids, world units).
  std::vector<solvers::RobotSpec> fleet;
  double total_length = 0;  ///< CE: sum of the tour lengths, world units
  double cq = 0;            ///< sample standard deviation / mean of the tour lengths (0 for k = 1)
  double lower_bound = 0;   ///< on max_time, seconds (problem::lower_bound of the fleet; on L when speeds are 1)
  /// Per robot: cities (0-based positions in Problem::input_cities(), visiting order, the depot
  /// excluded), length (world units) and path (closed polyline from the depot, in the input's
  /// own coordinates, map units).
  std::vector<problem::PlanTour> tours;
  double time_s = 0;   ///< see the header comment: solve + path building, seconds
  double check_s = 0;  ///< validation + lower bound, seconds
  int iterations = 0;  ///< SOM: epochs; GENIUS: tabu iterations (the hybrid: both)
  /// Best-so-far improvements (solvers/trace.hpp, finish_trace): seconds on the run's clock and
  /// the longest route time; the last point is max_time when the plan is feasible. Not in plan.json.
  std::vector<solvers::TracePoint> trace;
  solvers::SolveStatus status = solvers::SolveStatus::Converged;
  /// The tours in the Problem's terms (oracle ids, local frame): what plan_to_json and pictures use.
  problem::Solution solution;
  /// The validator's verdict (problem::validate). Not ok only through a bug in a solver, or
  /// OverLengthLimit (feasible == false).
  problem::Validation validation;
};

/// Checks the request (solver name, parameters against its schema, robots against the number of
/// goals and the fleet, time limit), runs the solver with SolverContext::goals and ::fleet, builds tours with exact lengths and
/// collision-free paths, validates them and computes the lower bound. Throws InputError naming the field
/// ("robots", "time_limit", "solver", a parameter key) for a bad request.
Plan plan(const Problem& problem, const PlanRequest& request);

/// plan.json text of a plan (problem::plan_to_json); `time_s` is null when `with_time` is false,
/// so equal plans give byte-identical files.
std::string plan_json_text(const Problem& problem, const Plan& plan, bool with_time);

}  // namespace polymtsp
