#include "polymtsp/solvers/hybrid/som_genius.hpp"

#include "polymtsp/solvers/genius/genius_solver.hpp"
#include "polymtsp/solvers/som/som_solver.hpp"

namespace polymtsp::solvers::hybrid {

namespace {
SolveResult solve_som_cc_genius(const SolverContext& ctx, const ParamValues& v) {
  const genius::GeniusParams gp = genius::params_from(v, genius::genius_fast());
  genius::check_memory(genius::matrix_nodes(ctx.oracle.city_count(), ctx.fleet));  // before SOM spends its time
  som::SomParams sp;
  sp.ring_length = som::RingLength::CityTour;
  const SolveResult first = som::solve_in_context(ctx, sp);
  // The fleet goes to both stages; the hard time limit (issue 15) is the run's one StopCondition,
  // shared by SOM and GENIUS, so the hybrid as a whole stops within it.
  SolveResult res =
      genius::solve(ctx.oracle, ctx.robots, gp, ctx.stop, ctx.seed, &first.tours, {ctx.goals, ctx.fleet}, ctx.scale);
  res.iterations += first.iterations;
  Trace trace = first.trace;  // one clock for both stages
  trace.append(res.trace);
  res.trace = std::move(trace);
  return res;
}
}  // namespace

SolverInfo describe_som_cc_genius() {
  return {"som-cc+genius",
          "SOM-cc (paper defaults), then GENIUS's min-max tabu search and US from its tours (beyond the paper)",
          genius::param_specs(genius::genius_fast()),
          true,
          solve_som_cc_genius,
          always_node_queries};
}

}  // namespace polymtsp::solvers::hybrid
