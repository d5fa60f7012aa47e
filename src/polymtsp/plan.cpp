#include "polymtsp/plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace polymtsp {

namespace {

void check_request(const Problem& pr, const PlanRequest& rq) {
  const int n = pr.size() - 1;
  if (n < 1) throw InputError(fmt::format("{}: no cities to visit besides the depot", pr.name()));
  solvers::check_robots(rq.robots, n, "robots");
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
  const solvers::SolverContext ctx{pr.oracle(), pr.scale(), pr.diagonal(), rq.robots, rq.seed, stop, rq.observer};
  const solvers::SolveResult res = solver.solve(ctx, values);
  Plan p;
  p.solver = solver.name;
  p.seed = rq.seed;
  p.robots = rq.robots;
  p.params = values.json();
  p.iterations = res.iterations;
  p.status = res.status;
  p.solution = problem::build_solution(pr, res.tours);
  p.time_s = stop.elapsed();
  p.validation = problem::validate(pr, p.solution, rq.robots);
  p.lower_bound = problem::lower_bound(pr, rq.robots);
  p.check_s = stop.elapsed() - p.time_s;
  p.max_length = p.solution.max_length();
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
