#include "polymtsp/plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace polymtsp {

namespace {

// The request's k: PlanRequest::robots, or the fleet's size for 0.
int robots_of(const Problem& pr, const PlanRequest& rq) {
  return rq.robots == 0 && pr.has_fleet() ? static_cast<int>(pr.fleet().size()) : rq.robots;
}

void check_request(const Problem& pr, const PlanRequest& rq) {
  const int n = pr.goal_count();
  if (n < 1) throw InputError(fmt::format("{}: no cities to visit besides the depot", pr.name()));
  if (rq.robots == 0) problem::check_fleet_fits(pr);  // the fleet alone says how many robots
  solvers::check_robots(robots_of(pr, rq), n, "robots");
  if (rq.time_limit && !(std::isfinite(*rq.time_limit) && *rq.time_limit > 0))
    throw InputError("time_limit", fmt::format("must be a positive number of seconds, got {}", *rq.time_limit));
}

std::vector<problem::PlanTour> input_tours(const Problem& pr, const problem::Solution& sol) {
  std::vector<problem::PlanTour> out;
  const geometry::Point o = pr.origin();
  for (const auto& t : sol.tours) {
    problem::PlanTour pt;
    for (int c : t.cities) pt.cities.push_back(pr.input_index(c));
    pt.length = t.length;
    pt.time = t.time;
    for (const auto& p : t.path) pt.path.push_back(p + o);
    out.push_back(std::move(pt));
  }
  return out;
}

}  // namespace

Plan plan(const Problem& pr, const PlanRequest& rq) {
  const solvers::StopCondition stop(rq.time_limit.value_or(std::numeric_limits<double>::infinity()), rq.cancel);
  const solvers::SolverInfo& solver = solvers::find_solver(rq.solver);
  const solvers::ParamValues values = solvers::resolve_params(solver, rq.params);
  check_request(pr, rq);
  // A problem built without node queries (ProblemOptions::node_queries) on a large map keeps no
  // vertex values: a SOM run would answer exactly but re-sum a predecessor chain per vertex read.
  const auto* geo = dynamic_cast<const paths::GeodesicOracle*>(&pr.oracle());
  if (geo && geo->layout() == paths::FieldLayout::Paths && solver.asks_node_queries(values, pr.goal_count()))
    throw InputError(
        fmt::format("solver {} asks node queries, but the problem was built without them "
                    "(ProblemOptions::node_queries, in Python the solvers= of the Problem, answered false for {} goals)",
                    solver.name, pr.goal_count()));
  const int k = robots_of(pr, rq);
  Plan p;
  p.fleet = pr.robot_specs(k);
  solvers::SolverContext ctx{pr.oracle(), pr.scale(), pr.diagonal(), k, rq.seed, stop, rq.observer};
  ctx.goals = pr.goal_count();
  // Null for the paper's fleet, stated or not: the solvers' single-depot path, the same plan.
  ctx.fleet = solvers::is_uniform(p.fleet) ? nullptr : &p.fleet;
  const solvers::SolveResult res = solver.solve(ctx, values);
  const double solved_s = stop.elapsed();
  p.solver = solver.name;
  p.seed = rq.seed;
  p.robots = k;
  p.params = values.json();
  p.iterations = res.iterations;
  p.status = res.status;
  if (res.tours.size() != p.fleet.size())  // a solver bug; build_solution needs one tour per robot
    throw std::logic_error(fmt::format("solver {} returned {} tours for {} robots", solver.name, res.tours.size(), k));
  p.solution = problem::build_solution(pr, res.tours, p.fleet);
  p.time_s = stop.elapsed();
  p.validation = problem::validate(pr, p.solution, p.fleet);
  p.lower_bound = problem::lower_bound(pr, p.fleet);
  p.check_s = stop.elapsed() - p.time_s;
  p.feasible = p.validation.status != problem::ValidationStatus::OverLengthLimit;
  if (!p.feasible) p.over_limit = problem::over_limit_message(pr, p.solution, p.fleet, "");
  p.max_length = p.solution.max_length();
  p.max_time = p.solution.max_time();
  p.trace = solvers::finish_trace(res.trace, p.max_time, p.feasible, solved_s);
  p.total_length = p.solution.total_length();
  p.cq = p.solution.cq();
  p.tours = input_tours(pr, p.solution);
  return p;
}

std::string plan_json_text(const Problem& pr, const Plan& p, bool with_time) {
  problem::PlanMeta meta;
  meta.solver = p.solver;
  meta.seed = p.seed;
  meta.robots = p.robots;
  meta.time_s = with_time ? p.time_s : -1;
  meta.lower_bound = p.lower_bound;
  meta.iterations = p.iterations;
  meta.status = solvers::status_name(p.status);
  return problem::plan_to_json(pr, p.solution, meta).dump(1) + "\n";
}

}  // namespace polymtsp
