// polymtsp bench and bench-report: experiment suites and their tables.
#include "cmd_bench.hpp"

#include <unistd.h>

#include <algorithm>
#include <thread>

#include "cli_common.hpp"
#include "polymtsp/bench/report.hpp"
#include "polymtsp/bench/runner.hpp"
#include "polymtsp/bench/suite.hpp"

namespace polymtsp::cli {

namespace {

struct BenchOptions {
  std::string suite, out, shard = "1/1";
  int jobs = 0;
  bool resume = false, list = false;
  std::vector<std::string> dirs;
  bool no_pictures = false;
};

int cmd_bench(const BenchOptions& bo) {
  bench::RunnerOptions ro;
  std::tie(ro.shard, ro.shards) = bench::parse_shard(bo.shard);
  const bench::Suite suite = bench::load_suite(bo.suite);
  const auto runs = bench::enumerate_runs(suite);
  if (bo.list) {
    for (const auto& r : runs) fmt::print("{}  seed={}\n", r.key, r.seed);
    return 0;
  }
  if (bo.out.empty()) throw InputError("bench needs --out DIR");
  ro.out_dir = bo.out;
  ro.jobs = bo.jobs > 0 ? bo.jobs : std::max(1u, std::thread::hardware_concurrency());
  ro.resume = bo.resume;
  const bool tty = isatty(2);
  int last_decile = -1;
  auto progress = [&](const bench::Progress& p) {
    if (p.done == 0) {  // the shard is claimed: nothing was refused
      fmt::print(stderr, "suite {}: {} runs in all; shard {}/{}: {} to do, {} already recorded; {} parallel jobs\n", suite.name,
                 runs.size(), ro.shard, ro.shards, p.total, p.skipped, ro.jobs);
      return;
    }
    const int width = 30;
    const int fill = p.total ? p.done * width / p.total : width;
    const std::string bar = std::string(fill, '=') + std::string(width - fill, ' ');
    const std::string text =
        fmt::format("[{}] {}/{} runs  {:.0f} s elapsed  ETA {:.0f} s  ({})", bar, p.done, p.total, p.elapsed, p.eta, p.last);
    if (tty) {
      fmt::print(stderr, "\r{:<140}", text.substr(0, 140));
      if (p.done == p.total) fmt::print(stderr, "\n");
    } else if (p.total && p.done * 10 / p.total != last_decile) {
      last_decile = p.done * 10 / p.total;
      fmt::print(stderr, "{}\n", text);
    }
  };
  const auto sum = bench::run_suite(suite, ro, progress);
  fmt::print("{} runs in this shard: {} done now, {} already recorded, {} invalid; {:.1f} s -> {}\n", sum.total, sum.ran,
             sum.skipped, sum.invalid, sum.seconds, sum.output);
  return sum.invalid > 0 ? 5 : 0;
}

int cmd_bench_report(const BenchOptions& bo) {
  if (bo.out.empty()) throw InputError("bench-report needs --out DIR");
  bench::ReportOptions ro;
  ro.dirs = bo.dirs;
  ro.out = bo.out;
  ro.pictures = !bo.no_pictures;
  const auto sum = bench::write_report(ro);
  for (const auto& d : sum.unrecorded_dirs)
    fmt::print(stderr, "polymtsp: warning: {} has no suite.json, so missing runs are not counted\n", d);
  if (sum.missing > 0)
    fmt::print(
        stderr,
        "polymtsp: warning: {} of the {} runs of the suite found, {} missing (first: {}); finish them with bench --resume\n",
        sum.expected - sum.missing, sum.expected, sum.missing, sum.first_missing);
  if (sum.duplicates > 0)
    fmt::print(stderr,
               "polymtsp: warning: {} runs recorded more than once (first: {}); each is counted once, from the first file it is "
               "found in\n",
               sum.duplicates, sum.first_duplicate);
  fmt::print("{} runs ({} invalid) over {} problems -> {}\n", sum.runs, sum.invalid, sum.problems, sum.markdown_path);
  return 0;
}

}  // namespace

void add_bench_commands(CLI::App& app, Commands& cmds) {
  auto bo = std::make_shared<BenchOptions>();
  auto* benchc = app.add_subcommand("bench", "run an experiment suite (problems x solvers x k x trials)");
  benchc->add_option("SUITE", bo->suite, "suite file (JSON), e.g. suites/small.json")->required();
  benchc->add_option("--out", bo->out, "folder for runs.jsonl (one JSON line per run) and sensed problems");
  add_integer(benchc, "--jobs,-j", bo->jobs, 0, kMaxThreads, "parallel runs (0 = all cores)")->default_str("0");
  benchc->add_option("--shard", bo->shard, "run slice I of N (e.g. a Slurm array task): I/N")->capture_default_str();
  benchc->add_flag("--resume", bo->resume, "skip runs already recorded in --out");
  benchc->add_flag("--list", bo->list, "print the runs and their seeds, run nothing");
  cmds.push_back({benchc, [bo] { return cmd_bench(*bo); }});
  auto* reportc = app.add_subcommand("bench-report", "tables and figures from one or more run folders (shards merge)");
  reportc->add_option("DIR", bo->dirs, "run folders")->required();
  reportc->add_option("--out", bo->out, "report folder (REPORT.md, CSV, PNG/SVG)");
  reportc->add_flag("--no-pictures", bo->no_pictures, "skip the best-solution pictures");
  cmds.push_back({reportc, [bo] { return cmd_bench_report(*bo); }});
}

}  // namespace polymtsp::cli
