#pragma once
// Every parameter of the hybrid genetic search (HGS) in one place, with its default, unit and
// limits. The registry row (hgs_solver.cpp) builds its schema from these defaults, so a default
// lives here only.
#include <cstdint>
#include <string>

namespace polymtsp::solvers::hgs {

struct HgsParams {
  /// Offspring generated (crossover + Split + local search each), iterations, >= 0. The
  /// deterministic budget: the same input, seed and iterations give the same plan. A time
  /// limit stops earlier (then the status is time_limit).
  int iterations = 3000;
  /// Minimum population size mu (Vidal 2012 §4), individuals, >= 2.
  int population = 10;
  /// Individuals educated from constructed tours at the start and at each restart, >= 1; the
  /// population then grows by offspring. Fewer than mu gets offspring going sooner, which is
  /// what a short time budget needs.
  int initial = 10;
  /// Under a time limit, the initial population (and each restart's) stops growing (at >= 2
  /// members) once its constructions have taken this fraction of the limit, so that a short
  /// budget goes to offspring (measured at 1 s on lin318, k = 3: 10 constructed individuals took
  /// about half the budget). In [0, 1]; no effect without a time limit (the iteration budget
  /// stays deterministic).
  double initial_share = 0.15;
  /// Under a time limit, the seed solver (seed_solver) gets this fraction of the time left when it
  /// starts (after the distance matrix). With all of it (1), a SOM-based seed cut short by the
  /// clock returned tours 4x longer than GENIUS's and left hgs no offspring (cha02 at d = 30,
  /// k = 3, 1 s); 0.3 cut off seeds that converge in time (potholes at 1 m, k = 3: mean of 5 seeds
  /// 96.03 vs 95.00 with 0.5); docs/RESULTS.md "Short budgets". In [0, 1]; no effect without a
  /// time limit.
  double seed_share = 0.5;
  /// Generation size lambda: offspring added before survivor selection cuts back to mu,
  /// individuals, >= 1.
  int generation = 20;
  /// Elite individuals protected by the biased fitness (cost rank dominates), >= 0, < population.
  int elite = 4;
  /// Closest individuals averaged for the diversity contribution (broken-pairs distance), >= 1.
  int close = 5;
  /// Granularity: each goal's neighbour list holds its `granularity` nearest goals, >= 1.
  int granularity = 12;
  /// Restart (keep the best, draw a new population) after this many offspring without a better
  /// best solution, iterations, >= 1.
  int restart_after = 1500;
  /// Penalty weight on a battery-limit excess: route cost = time + penalty x excess time
  /// (excess length x scale / speed), dimensionless, >= 0.
  double penalty = 100;
  /// Initial tours: randomised nearest neighbour taking the second nearest free goal with this
  /// probability per step, in [0, 1].
  double init_noise = 0.3;
  /// Move acceptance in the local search. Global (0): lexicographic over the whole solution,
  /// the longest route cost then the total. Pair (1): over the two changed routes, their larger
  /// cost then their sum (never raises the longest route either; balances the routes off the
  /// critical one too).
  int pair_acceptance = 0;
  /// Seed the population with this registry solver's solution (issue 15 item 1): "none",
  /// "som-cc" or "som-cc+genius" (both take the fleet); only up to `seed_max_goals` goals. The seed is educated like any
  /// individual, so the result is never worse than the seed. som-cc+genius by default: on set S
  /// at 1 s (one seed each, docs/RESULTS.md) it lowered hgs's mean gap (0.99 % with som-cc, 0.86 %)
  /// and costs 0.01-0.6 s up to n = 318.
  std::string seed_solver = "som-cc+genius";
  /// See seed_solver, goals. The limit keeps GENIUS's quadratic memory and its unpolled phases
  /// (until the fleet solvers' time-limit fix lands) away from large instances.
  int seed_max_goals = 500;
  /// 1: after each granular descent, try every relocation of the longest route's goals into
  /// every position of the other routes (focus on the longest route); 0: granular moves only.
  int focus = 1;
  /// 1: after an improving granular pass, the next pass rescans only goals whose neighbourhood
  /// (route, neighbours, the 3 goals after them) or whose neighbours' neighbourhoods changed, and
  /// a full pass confirms once those converge; 0: every pass is full (rescans every goal of every
  /// changed route, i.e. nearly all goals when routes are few and long).
  int local_passes = 1;
  /// Iterated local search on the best individual after each educated individual (initial or
  /// offspring): ceil(kick_rate x goals) kicks, each a double bridge inside one route repaired by
  /// local passes and kept when better (genetic.cpp); kicks per goal, >= 0 (0: none). Per goal so
  /// that the work per offspring follows n. Measured with fixed counts (docs/RESULTS.md "Kicks"):
  /// set S at 1 s x 3 seeds, mean gap 0.59 % without kicks, 0.24 % with 100 and 0.27 % with 1000
  /// per offspring (0.3-20 per goal); n = 1000 / 3000 / 6000 at 10 s, 100 kicks -0.07 / -3.57 /
  /// +2.00 %, 1000 kicks -0.89 / -3.21 / -0.11 % against the best of every solver at 100 s without
  /// kicks. 0.25 keeps the iteration budget's time moderate at small n, where a kick disturbs most
  /// of a route (warehouse, 41 goals, 3000 iterations: 1.6 s CPU without kicks, 8.0 s with 0.25,
  /// 26 s with 1).
  double kick_rate = 0.25;
  /// Longest segment a kick moves, goals, >= 1.
  int kick_length = 30;
  /// 1: the granular search also tries cross-exchanges of segments of up to 3 goals between two
  /// routes (moves/cross_exchange.cpp), 0: not.
  int cross_exchange = 0;
};

}  // namespace polymtsp::solvers::hgs
