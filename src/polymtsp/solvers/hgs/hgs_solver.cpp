#include "polymtsp/solvers/hgs/hgs_solver.hpp"

#include <limits>

#include "polymtsp/solvers/hgs/fallback.hpp"
#include "polymtsp/solvers/hgs/genetic.hpp"

namespace polymtsp::solvers::hgs {

std::vector<ParamSpec> param_specs(const HgsParams& d) {
  constexpr double kMax = std::numeric_limits<int>::max();
  return {
      {"iterations",
       ParamType::Integer,
       0,
       kMax,
       d.iterations,
       "iterations",
       "offspring generated (crossover, Split, local search); the deterministic budget",
       {}},
      {"population", ParamType::Integer, 2, 10000, d.population, "individuals", "minimum population size mu", {}},
      {"initial",
       ParamType::Integer,
       1,
       10000,
       d.initial,
       "individuals",
       "individuals built from constructed tours at the start and at each restart",
       {}},
      {"initial_share",
       ParamType::Real,
       0,
       1,
       d.initial_share,
       "",
       "under a time limit, stop building the initial population after this fraction of it",
       {}},
      {"seed_share", ParamType::Real, 0, 1, d.seed_share, "", "under a time limit, the seed solver's fraction of it", {}},
      {"generation",
       ParamType::Integer,
       1,
       10000,
       d.generation,
       "individuals",
       "offspring added before survivor selection cuts back to mu",
       {}},
      {"elite", ParamType::Integer, 0, 10000, d.elite, "individuals", "members the biased fitness protects by cost", {}},
      {"close", ParamType::Integer, 1, 10000, d.close, "individuals", "nearest members averaged for the diversity", {}},
      {"granularity", ParamType::Integer, 1, kMax, d.granularity, "goals", "neighbour list length of each goal", {}},
      {"restart_after",
       ParamType::Integer,
       1,
       kMax,
       d.restart_after,
       "iterations",
       "new population (best kept) after this many offspring without a better best",
       {}},
      {"penalty", ParamType::Real, 0, 1e9, d.penalty, "", "weight of a battery-limit excess time in a route's cost", {}},
      {"init_noise",
       ParamType::Real,
       0,
       1,
       d.init_noise,
       "",
       "initial tours: probability of taking the second nearest free goal per step",
       {}},
      {"pair_acceptance",
       ParamType::Integer,
       0,
       1,
       d.pair_acceptance,
       "",
       "0: accept by the longest route then the total; 1: by the two changed routes' larger cost then their sum",
       {}},
      {"seed_solver",
       ParamType::Choice,
       0,
       0,
       d.seed_solver,
       "",
       "solver whose solution seeds the population",
       {"none", "som-cc", "som-cc+genius"}},
      {"seed_max_goals", ParamType::Integer, 0, kMax, d.seed_max_goals, "goals", "seed only up to this many goals", {}},
      {"cross_exchange",
       ParamType::Integer,
       0,
       1,
       d.cross_exchange,
       "",
       "1: also exchange segments of up to 3 goals between two routes",
       {}},
      {"local_passes",
       ParamType::Integer,
       0,
       1,
       d.local_passes,
       "",
       "1: after an improving pass rescan only goals whose neighbourhood changed, then confirm with a full pass",
       {}},
      {"kick_rate",
       ParamType::Real,
       0,
       1e6,
       d.kick_rate,
       "kicks per goal",
       "iterated local search after each educated individual: ceil(kick_rate x goals) kicks (double bridge in a route, local "
       "repair) on the best",
       {}},
      {"kick_length", ParamType::Integer, 1, kMax, d.kick_length, "goals", "longest segment a kick moves", {}},
      {"focus", ParamType::Integer, 0, 2, d.focus, "", "1: relocate the longest route's goals to every position", {}},
  };
}

HgsParams params_from(const ParamValues& v) {
  HgsParams p;
  p.iterations = v.integer("iterations");
  p.population = v.integer("population");
  p.generation = v.integer("generation");
  p.initial = v.integer("initial");
  p.initial_share = v.real("initial_share");
  p.seed_share = v.real("seed_share");
  p.elite = v.integer("elite");
  p.close = v.integer("close");
  p.granularity = v.integer("granularity");
  p.restart_after = v.integer("restart_after");
  p.penalty = v.real("penalty");
  p.init_noise = v.real("init_noise");
  p.focus = v.integer("focus");
  p.cross_exchange = v.integer("cross_exchange");
  p.local_passes = v.integer("local_passes");
  p.kick_rate = v.real("kick_rate");
  p.kick_length = v.integer("kick_length");
  p.seed_max_goals = v.integer("seed_max_goals");
  p.seed_solver = v.choice("seed_solver");
  p.pair_acceptance = v.integer("pair_acceptance");
  return p;
}

bool seeds(const HgsParams& params, int goals) { return params.seed_solver != "none" && goals <= params.seed_max_goals; }

SolveResult solve(const SolverContext& ctx, const HgsParams& params) {
  const int n = goal_count(ctx);
  check_robots(ctx.robots, n);
  SolveResult res;
  const std::optional<Instance> ins =
      Instance::build(ctx.oracle, ctx.scale, n, fleet_of(ctx), params.granularity, params.penalty, ctx.stop);
  if (!ins) {
    res.status = SolveStatus::TimeLimit;
    res.tours = space_filling_runs(ctx.oracle, n, ctx.robots);
    return res;
  }
  Genetic ga(*ins, params, ctx.seed, ctx.stop, ctx.observer);
  std::vector<std::vector<int>> seed;
  Trace seed_trace;
  // Every registry solver takes the fleet (issue 14), so the seed also serves fleets; SOM-cc's
  // length-limit repair often makes it the only feasible individual of a limited run.
  if (seeds(params, n)) {
    const SolverInfo& seeder = find_solver(params.seed_solver);
    const Observer quiet;                       // the seed's epochs are not this run's iterations
    const double seed_t0 = ctx.stop.elapsed();  // the seed's clock starts here
    const StopCondition seed_stop = ctx.stop.share_of_rest(params.seed_share);
    const SolverContext sub{ctx.oracle, ctx.scale, ctx.diagonal, ctx.robots, ctx.seed, seed_stop, quiet, ctx.goals, ctx.fleet};
    SolveResult seeded = seeder.solve(sub, resolve_params(seeder, nlohmann::json::object()));
    seed = std::move(seeded.tours);
    seed_trace.append(seeded.trace, seed_t0);  // the seed solver's improvements are this run's too
  }
  const Individual best = ga.run(res.status, res.iterations, seed.empty() ? nullptr : &seed);
  res.tours = best.routes;
  res.trace = std::move(seed_trace);
  res.trace.append(ga.trace());
  // The penalty can leave the best individual just over a battery limit (measured: 0.24 m over 45 m
  // on suites/fleet.json potholes_limit, all seeds); the greedy repair moves goals to routes that
  // stay within their limits, and is a no-op without limits or when already feasible.
  repair_length_limits(ctx.oracle, ctx.scale, fleet_of(ctx), res.tours);
  return res;
}

SolverInfo describe_hgs() {
  return {"hgs",
          "hybrid genetic search for the min-max mTSP: giant tours, exact min-max Split, OX, granular local search, "
          "broken-pairs diversity",
          param_specs(HgsParams{}), false,
          [](const SolverContext& ctx, const ParamValues& v) { return solve(ctx, params_from(v)); },
          // Only the SOM seed asks node queries.
          [](const ParamValues& v, int goals) { return seeds(params_from(v), goals); }};
}

}  // namespace polymtsp::solvers::hgs
