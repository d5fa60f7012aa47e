// SOM solve time with preprocessing split (issue: SOM). n cities at random in W, k robots.
#include <benchmark/benchmark.h>
#include <time.h>

#include <chrono>
#include <fstream>
#include <string>

#include "bench_support.hpp"
#include "polymtsp/io/load_problem.hpp"
#include "polymtsp/problem/problem.hpp"
#include "polymtsp/problem/solution.hpp"
#include "polymtsp/solvers/som/som.hpp"

using namespace polymtsp;

// CPU seconds of this process: on the shared, loaded VM the wall clock also counts the time other
// sessions hold the core, CPU time much less so (with one preprocessing thread both measure the
// same work).
static double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

static void BM_Som(benchmark::State& state, const char* rel, solvers::som::RingLength variant) {
  const int n = static_cast<int>(state.range(0)), k = static_cast<int>(state.range(1));
  const int threads = state.range(2) > 0 ? static_cast<int>(state.range(2)) : 1;
  io::MapFile file = io::read_map_file(bench::data_file(rel));
  const geometry::Domain d(file.border, file.holes, file.scale);
  file.cities = bench::random_cities(d, n, 42);
  problem::ProblemOptions opt;
  opt.threads = threads;  // preprocessing threads; the SOM itself is sequential
  solvers::som::SomParams params;
  params.ring_length = variant;
  double prep = 0, som = 0, prep_cpu = 0, som_cpu = 0, L = 0, epochs = 0;
  bench::reset_peak_rss();
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    const problem::Problem pr = io::problem_from_file(file, opt);
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = cpu_seconds();
    const auto res = solvers::som::solve(pr.oracle(), k, pr.scale(), pr.diagonal(), params, solvers::StopCondition(), 7);
    const auto t2 = std::chrono::steady_clock::now();
    const double c2 = cpu_seconds();
    prep = std::chrono::duration<double>(t1 - t0).count();
    som = std::chrono::duration<double>(t2 - t1).count();
    prep_cpu = c1 - c0;
    som_cpu = c2 - c1;
    L = problem::build_solution(pr, res.tours).max_length();
    epochs = res.iterations;
  }
  state.counters["prep_s"] = prep;
  state.counters["epochs_s"] = som;
  state.counters["prep_cpu_s"] = prep_cpu;  // all threads' CPU time
  state.counters["epochs_cpu_s"] = som_cpu;
  state.counters["epochs"] = epochs;
  state.counters["L"] = L;
  state.counters["peak_rss_mb"] = bench::peak_rss_mb();  // preprocessing and SOM (issue 16 item 5)
}
BENCHMARK_CAPTURE(BM_Som, cc_cha02_2108v, "maps/iron-harvest/cha02.txt", solvers::som::RingLength::CityTour)
    ->Args({570, 3, 1})
    ->Args({570, 3, 2})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Som, nm_cha02_2108v, "maps/iron-harvest/cha02.txt", solvers::som::RingLength::NodeNode)
    ->Args({570, 3, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_Som, cc_potholes, "maps/potholes.txt", solvers::som::RingLength::CityTour)
    ->Args({68, 3, 1})
    ->Args({282, 3, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);
// Growth with n on one map (issue 16 item 5): the same 2 108-vertex map, n random cities,
// k = 3, one preprocessing thread. scripts/growth.sh turns these rows into a table and a plot.
BENCHMARK_CAPTURE(BM_Som, cc_growth_cha02, "maps/iron-harvest/cha02.txt", solvers::som::RingLength::CityTour)
    ->Args({100, 3, 1})
    ->Args({200, 3, 1})
    ->Args({500, 3, 1})
    ->Args({1000, 3, 1})
    ->Args({2000, 3, 1})
    ->Args({5000, 3, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

BENCHMARK_MAIN();
