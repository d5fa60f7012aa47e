#include "polymtsp/solvers/som/som_solver.hpp"

#include <limits>

#include "polymtsp/solvers/polish/polish.hpp"

namespace polymtsp::solvers::som {

std::vector<ParamSpec> param_specs() {
  const SomParams d;
  return {
      {"epochs",
       ParamType::Integer,
       1,
       std::numeric_limits<int>::max(),
       d.max_epochs,
       "epochs",
       "learning epoch limit (paper: 180)",
       {}},
      {"ring_refresh",
       ParamType::Choice,
       0,
       0,
       "presentation",
       "",
       "when ring lengths of eq. (6) are recomputed: after each adaptation of the winner's ring (presentation) or once per "
       "epoch (epoch)",
       {"presentation", "epoch"}},
      {"polish",
       ParamType::Integer,
       0,
       1,
       d.polish ? 1 : 0,
       "",
       "1: after learning, 2-opt and or-opt each tour and move goals off the longest on the exact distances (beyond "
       "the paper); 0: the paper's SOM",
       {}},
  };
}

SomParams params_from(const ParamValues& values, RingLength variant) {
  SomParams sp;
  sp.ring_length = variant;
  sp.max_epochs = values.integer("epochs");
  sp.refresh = values.choice("ring_refresh") == "epoch" ? RingRefresh::PerEpoch : RingRefresh::PerPresentation;
  sp.polish = values.integer("polish") == 1;
  return sp;
}

SolveResult solve_in_context(const SolverContext& ctx, const SomParams& params) {
  EpochObserver epoch_observer;
  if (ctx.observer)
    epoch_observer = [&ctx](int epoch, const std::vector<std::vector<paths::Node>>& rings, double gain, double error) {
      Snapshot s;
      s.iteration = epoch;
      s.elapsed_s = ctx.stop.elapsed();
      s.rings = &rings;
      s.gain = gain;
      s.error = error;
      ctx.observer(s);
    };
  SolveResult res =
      solve(ctx.oracle, ctx.robots, ctx.scale, ctx.diagonal, params, ctx.stop, ctx.seed, epoch_observer, {ctx.goals, ctx.fleet});
  if (params.polish && !polish::polish(ctx.oracle, ctx.scale, goal_count(ctx), fleet_of(ctx), ctx.seed, ctx.stop, res.tours))
    res.status = SolveStatus::TimeLimit;
  return res;
}

SolverInfo describe_som_cc() {
  return {
      "som-cc",
      "SOM with ring lengths from the city tours the rings represent (paper §5), the paper's best variant",
      param_specs(),
      true,
      [](const SolverContext& ctx, const ParamValues& v) { return solve_in_context(ctx, params_from(v, RingLength::CityTour)); },
      always_node_queries};
}

SolverInfo describe_som_nm() {
  return {
      "som-nm",
      "SOM with ring lengths from the node-node paths along the rings (paper §4.4)",
      param_specs(),
      true,
      [](const SolverContext& ctx, const ParamValues& v) { return solve_in_context(ctx, params_from(v, RingLength::NodeNode)); },
      always_node_queries};
}

}  // namespace polymtsp::solvers::som
