#include "polymtsp/solvers/genius/genius_solver.hpp"

#include <limits>

namespace polymtsp::solvers::genius {

std::vector<ParamSpec> param_specs(const GeniusParams& d) {
  constexpr double kMax = std::numeric_limits<int>::max();
  return {
      {"p", ParamType::Integer, 1, kMax, d.p, "", "GENI neighbourhood size: insertions between the p nearest tour vertices", {}},
      {"q", ParamType::Integer, 1, kMax, d.q, "tours", "tours considered for a city: its q nearest", {}},
      {"tmax",
       ParamType::Integer,
       0,
       kMax,
       d.t_max,
       "iterations",
       "stop after this many tabu iterations without a shorter longest tour",
       {}},
  };
}

GeniusParams params_from(const ParamValues& values, GeniusParams base) {
  base.p = values.integer("p");
  base.q = values.integer("q");
  base.t_max = values.integer("tmax");
  return base;
}

namespace {
SolverInfo describe(const char* name, const char* description, const GeniusParams& defaults) {
  return {name,
          description,
          param_specs(defaults),
          false,
          [defaults](const SolverContext& ctx, const ParamValues& v) {
            return solve(ctx.oracle, ctx.robots, params_from(v, defaults), ctx.stop, ctx.seed, nullptr, {ctx.goals, ctx.fleet},
                         ctx.scale);
          },
          /*node_queries: never*/ {}};
}
}  // namespace

SolverInfo describe_genius_fast() {
  return describe("genius-fast", "GENIUS min-max tabu search, fast setting (p = 5, tmax = 10; paper §4.1)", genius_fast());
}

SolverInfo describe_genius_quality() {
  return describe("genius-quality", "GENIUS min-max tabu search, quality setting (p = 14, tmax = 100; paper §4.1)",
                  genius_quality());
}

}  // namespace polymtsp::solvers::genius
