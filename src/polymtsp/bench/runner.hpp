#pragma once
// Runs a suite: every (problem, solver, k, trial) cell, in parallel, appending one JSON line per
// finished run; resumable and shardable. Library code: reports progress through a callback.
#include <functional>
#include <string>

#include "polymtsp/bench/suite.hpp"

namespace polymtsp::bench {

struct RunnerOptions {
  std::string out_dir;  ///< created if missing
  int jobs = 1;         ///< parallel runs (>= 1)
  int shard = 1;        ///< this machine's slice, 1-based
  int shards = 1;       ///< number of slices: run r belongs to shard (r mod shards) + 1
  bool resume = false;  ///< skip runs already recorded in out_dir
};

/// Reported once with done = 0 when the shard is claimed (every refusal is behind), then after
/// every finished run.
struct Progress {
  int done = 0;        ///< runs finished in this invocation
  int total = 0;       ///< runs to do in this invocation
  int skipped = 0;     ///< already recorded (resume)
  double elapsed = 0;  ///< seconds
  double eta = 0;      ///< seconds, estimated
  std::string last;    ///< key of the run just finished
};

struct RunnerSummary {
  int total = 0, skipped = 0, ran = 0, invalid = 0;
  double seconds = 0;
  std::string output;  ///< the JSON-lines file written
};

/// Prepares the problems with runs to do first (sensing where the suite asks for it; cached as
/// out_dir/problems/NAME-KEY.txt, ProblemSpec::sensing_key), before out_dir is created or
/// touched; then claims the shard's run file (ShardWriter, run_store.hpp) and runs. Throws
/// InputError on bad input before any run: a malformed POLYMTSP_MEMORY_LIMIT_MB, bad problems (or a k above a problem's cities),
/// another writer of this shard or of another shard count, another suite in the folder, or,
/// without `resume`, runs of this shard already recorded in the folder.
RunnerSummary run_suite(const Suite& suite, const RunnerOptions& opt, const std::function<void(const Progress&)>& progress);

}  // namespace polymtsp::bench
