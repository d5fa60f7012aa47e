#pragma once
// Registry row of the hybrid genetic search for the min-max mTSP (issue 15) and its entry.
#include "polymtsp/solvers/hgs/params.hpp"
#include "polymtsp/solvers/registry.hpp"

namespace polymtsp::solvers::hgs {

SolverInfo describe_hgs();

/// The schema of HgsParams, defaults from `d`.
std::vector<ParamSpec> param_specs(const HgsParams& d);
HgsParams params_from(const ParamValues& values);

/// Whether a run on `goals` goals seeds its population with params.seed_solver (a SOM solver:
/// the only part of HGS that asks node queries).
bool seeds(const HgsParams& params, int goals);

/// Runs HGS on the context's goals and fleet. Deterministic per seed and parameters when no
/// time limit cuts it short. Out of time before the distance matrix exists: the goals along a
/// space-filling curve cut into k runs (fallback.hpp; a valid plan; status time_limit).
SolveResult solve(const SolverContext& ctx, const HgsParams& params);

}  // namespace polymtsp::solvers::hgs
