#pragma once
// Registry rows of the paper's SOM variants (§4.2, §5) and the parameters they expose.
#include "polymtsp/solvers/registry.hpp"
#include "polymtsp/solvers/som/som.hpp"

namespace polymtsp::solvers::som {

SolverInfo describe_som_cc();
SolverInfo describe_som_nm();

/// The SOM parameters a run may set (epochs, ring_refresh, polish), with the paper's defaults.
std::vector<ParamSpec> param_specs();
/// SomParams of a variant with the run's values applied.
SomParams params_from(const ParamValues& values, RingLength variant);
/// Runs the SOM variant in the run's context; the observer sees every epoch's rings.
SolveResult solve_in_context(const SolverContext& ctx, const SomParams& params);

}  // namespace polymtsp::solvers::som
