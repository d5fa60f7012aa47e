#include "polymtsp/bench/runner.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <thread>

#include "polymtsp/bench/run_store.hpp"
#include "polymtsp/geometry/error.hpp"
#include "polymtsp/io/load_problem.hpp"
#include "polymtsp/io/map_file.hpp"
#include "polymtsp/io/map_writer.hpp"
#include "polymtsp/parallel_for.hpp"
#include "polymtsp/plan.hpp"
#include "polymtsp/problem/problem.hpp"
#include "polymtsp/problem/solution.hpp"
#include "polymtsp/sensing/sensor_placement.hpp"
#include "polymtsp/solvers/registry.hpp"
#include "polymtsp_build_commit.hpp"  // POLYMTSP_VERSION, generated at build time

namespace polymtsp::bench {

namespace fs = std::filesystem;

namespace {

std::string hostname() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string lower(std::string x) {
  std::transform(x.begin(), x.end(), x.begin(), [](unsigned char c) { return std::tolower(c); });
  return x;
}

// A problem ready to run: its file (for the run lines and the report) and, for a sensed problem
// not cached yet, the text to cache there once the folder is claimed.
struct Prepared {
  std::string file;
  std::string cache_text;
  std::unique_ptr<problem::Problem> problem;
};

// Loads a suite problem, sensing its cities where the suite asks (paper §6), without writing
// anything: a bad problem is refused before the output folder is touched. `runs`: the suite's
// solvers on p, for ProblemOptions::node_queries.
Prepared load_or_sense(const ProblemSpec& p, const fs::path& dir, int threads,
                       const std::vector<std::pair<std::string, nlohmann::json>>& runs) {
  problem::ProblemOptions po;
  po.node_queries = [&runs](int goals) { return solvers::any_node_queries(runs, goals); };
  po.robot_radius = p.robot_radius;  // resolved by the suite reader (the file's ROBOT_RADIUS when left out)
  po.threads = threads;
  po.fleet = p.fleet;  // its points are checked against the free space here, before the folder is touched
  Prepared out;
  try {
    if (!p.depot.empty()) problem::parse_depot(p.depot, po);
    if (!p.range) {
      out.file = p.path;
      out.problem = std::make_unique<problem::Problem>(io::load_problem(out.file, po));
      return out;
    }
    // Keyed by what decides the cities (map bytes, range, radius, seed): a cache made with other
    // settings, e.g. before the suite's range was edited, is never reused. Names are checked safe.
    if (p.sensing_key.empty()) throw std::logic_error("ProblemSpec::sensing_key unset: suites come from parse_suite_text");
    const fs::path cache = dir / "problems" / (p.name + "-" + p.sensing_key + ".txt");
    out.file = cache.string();
    std::error_code ec;
    if (fs::exists(cache, ec)) {
      out.problem = std::make_unique<problem::Problem>(io::load_problem(out.file, po));
      return out;
    }
    const io::MapFile m = io::read_map_file(p.path);
    if (!m.has_map) throw InputError(fmt::format("sensing needs a map, {} is an instance", p.path));
    // Only the largest free-space component (the centre depot's): a suite's problem must be
    // solvable, and solve refuses cities that its robots cannot reach (docs/BENCH.md).
    const double radius = p.robot_radius.value_or(m.robot_radius);
    const mesh::Environment env(std::move(problem::free_space(io::problem_input(m), radius).components.front()));
    sensing::PlacementParams prm;
    prm.range = *p.range / m.scale;
    prm.seed = p.sensing_seed;
    auto res = sensing::place_sensors(env, prm);
    sensing::make_representable({&env}, res.locations, m.origin);  // as the cached file holds them
    out.cache_text = io::map_points_text(m.border, m.holes, res.locations, m.scale,
                                         {{"NAME", p.name},
                                          {"SENSING_RANGE", fmt::format("{:.17g}", *p.range)},
                                          {"ROBOT_RADIUS", fmt::format("{:.17g}", radius)},
                                          {"SEED", fmt::format("{}", p.sensing_seed)}},
                                         m.origin);
    // Parsed from the text to be cached, so this run and a later resume see the same problem.
    out.problem = std::make_unique<problem::Problem>(io::problem_from_file(io::parse_map_text(out.cache_text, out.file), po));
  } catch (const InputError& e) {
    throw InputError(fmt::format("problem '{}': {}", p.name, e.what()));
  }
  return out;
}

// A problem ready to run, refused with its name when it does not load or when one of its k
// exceeds its cities (every run would only record that error).
Prepared prepare_problem(const Suite& s, const ProblemSpec& p, const fs::path& dir, int threads) {
  Prepared out = load_or_sense(p, dir, threads, problem_solvers(s, p));
  try {
    if (p.fleet) {
      problem::check_fleet_fits(*out.problem);  // k is the fleet's size
      return out;
    }
    for (int k : problem_ks(s, p)) solvers::check_robots(k, out.problem->goal_count(), "k");
  } catch (const InputError& e) {
    throw InputError(fmt::format("problem '{}': {}", p.name, e.what()));
  }
  return out;
}

// Writes a sensed problem's cache file (tmp + rename: concurrent shards write the same text).
void write_cache(const Prepared& p) {
  if (p.cache_text.empty()) return;
  const fs::path out(p.file);
  std::error_code ec;
  if (fs::exists(out, ec)) return;
  fs::create_directories(out.parent_path());
  const fs::path tmp = out.string() + fmt::format(".{}.tmp", getpid());
  {
    std::ofstream f(tmp);
    f << p.cache_text;
    if (!f.flush()) throw InputError(fmt::format("{}: cannot write", tmp.string()));
  }
  fs::rename(tmp, out);
}

// Best-known values (lower-case instance name, salesmen) for Euclidean instances.
std::map<std::pair<std::string, int>, double> read_best_known(const std::string& csv) {
  std::map<std::pair<std::string, int>, double> best_known;
  if (csv.empty()) return best_known;
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    size_t a = 0;
    for (size_t b; (b = line.find(',', a)) != std::string::npos; a = b + 1) f.push_back(line.substr(a, b - a));
    f.push_back(line.substr(a));
    if (f.size() < 3) continue;
    try {
      best_known[{lower(f[0]), std::stoi(f[1])}] = std::stod(f[2]);
    } catch (const std::exception&) {
      throw InputError(fmt::format("{}: bad line '{}'", csv, line));
    }
  }
  return best_known;
}

// The runs of this shard that `recorded` does not hold.
std::vector<RunSpec> runs_to_do(const std::vector<RunSpec>& all, const RunnerOptions& opt, const std::set<std::string>& recorded,
                                RunnerSummary& sum) {
  std::vector<RunSpec> todo;
  sum.total = sum.skipped = 0;
  for (size_t r = 0; r < all.size(); ++r) {
    if (static_cast<int>(r % opt.shards) + 1 != opt.shard) continue;
    ++sum.total;
    if (recorded.count(all[r].key))
      ++sum.skipped;
    else
      todo.push_back(all[r]);
  }
  return todo;
}

void refuse_recorded_without_resume(const RunnerOptions& opt, const RunnerSummary& sum) {
  if (opt.resume || sum.skipped == 0) return;
  throw InputError(fmt::format("{} already holds {} of the {} runs of shard {}/{}: use --resume to continue, or another --out",
                               opt.out_dir, sum.skipped, sum.total, opt.shard, opt.shards));
}

// The run's identity and setting: everything in its line before the result.
nlohmann::json describe_run(const Suite& suite, const RunSpec& r, const Prepared& prep,
                            const std::map<std::pair<std::string, int>, double>& best_known, const std::string& host) {
  const auto& ps = suite.problems[r.problem];
  const auto& sv = suite.solvers[r.solver];
  const problem::Problem& pr = *prep.problem;
  nlohmann::json line;
  line["key"] = r.key;
  line["suite"] = suite.name;
  line["problem"] = ps.name;
  line["set"] = ps.set;
  line["problem_file"] = prep.file;
  line["depot_rule"] = ps.depot;
  line["robot_radius"] = pr.robot_radius();  // the radius used (the file's ROBOT_RADIUS when the suite has none)
  line["solver"] = sv.name;
  line["algorithm"] = sv.solver;
  line["params"] = sv.params;
  line["k"] = r.k;
  line["trial"] = r.trial;
  line["seed"] = r.seed;
  line["n"] = pr.goal_count();
  if (ps.fleet) line["fleet"] = ps.fleet_json;  // bench-report rebuilds the problem with it (pictures)
  line["prep_s"] = pr.preprocessing_seconds();
  if (!pr.has_map()) {
    // By the instance's own name, else by the file name without its "_m" suffix (some
    // headers are misspelt, e.g. "koA200" in kroa200_10.txt).
    auto it = best_known.find({lower(pr.name()), r.k});
    if (it == best_known.end()) {
      std::string stem = fs::path(prep.file).stem().string();
      if (const size_t u = stem.rfind('_'); u != std::string::npos) stem = stem.substr(0, u);
      it = best_known.find({lower(stem), r.k});
    }
    if (it != best_known.end()) line["best_known"] = it->second;
  }
  line["host"] = host;
  line["version"] = POLYMTSP_VERSION;
  return line;
}

// Plans the run through the facade (the same call as `polymtsp solve`) and adds its result to
// the line; an error becomes an invalid run. Returns whether the run is valid: a plan over a
// robot's max_length is valid but infeasible ("feasible": false, "over_limit" says by how much),
// as `polymtsp solve` writes it (exit 3), so the report can count the feasibility rate.
bool add_result(nlohmann::json& line, const problem::Problem& pr, const RunSpec& r, const SolverSpec& sv, double time_limit) {
  try {
    PlanRequest rq;
    rq.robots = r.k;
    rq.solver = sv.solver;
    rq.seed = r.seed;
    rq.time_limit = time_limit;
    rq.params = sv.params;
    const Plan p = plan(pr, rq);
    const bool valid = p.validation.ok() || p.validation.status == problem::ValidationStatus::OverLengthLimit;
    line["L"] = p.max_length;
    line["max_time"] = p.max_time;
    line["feasible"] = p.feasible;
    if (!p.feasible) line["over_limit"] = p.over_limit;
    line["CE"] = p.total_length;
    line["CQ"] = p.cq;
    line["time_s"] = p.time_s;
    line["iterations"] = p.iterations;
    line["status"] = solvers::status_name(p.status);
    line["valid"] = valid;
    line["validation"] = p.validation.detail;
    line["lower_bound"] = p.lower_bound;
    line["trace"] = trace_json(p.trace);
    nlohmann::json tours = nlohmann::json::array();
    for (const auto& t : p.tours) tours.push_back(t.cities);
    line["tours"] = tours;
    return valid;
  } catch (const std::exception& e) {
    line["valid"] = false;
    line["validation"] = std::string("error: ") + e.what();
    return false;
  }
}

}  // namespace

RunnerSummary run_suite(const Suite& suite, const RunnerOptions& opt, const std::function<void(const Progress&)>& progress) {
  if (opt.jobs < 1) throw InputError(fmt::format("--jobs must be >= 1, got {}", opt.jobs));
  if (opt.shards < 1 || opt.shard < 1 || opt.shard > opt.shards)
    throw InputError(fmt::format("bad shard {}/{}: expected I/N with 1 <= I <= N", opt.shard, opt.shards));
  // A malformed POLYMTSP_MEMORY_LIMIT_MB is refused here, not blamed on a problem or recorded as
  // every run's error (the solvers read it too).
  (void)problem::memory_limit_mb();
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path dir(opt.out_dir);
  const auto all = enumerate_runs(suite);
  SuiteRecord record{suite.name, suite.source, suite_fingerprint(suite), cell_fingerprints(suite), {}};
  for (const auto& r : all) record.keys.push_back(r.key);
  RunnerSummary sum;
  // 1. Read only: which problems are needed, and whether they load, before the folder is touched.
  // Another shard count may still add runs, so this is settled again once the shard is claimed.
  refuse_other_writers(dir, opt.shard, opt.shards);
  refuse_other_suite(dir, record);
  auto todo = runs_to_do(all, opt, recorded_keys(dir), sum);
  refuse_recorded_without_resume(opt, sum);
  const auto best_known = read_best_known(suite.best_known_csv);
  const size_t P = suite.problems.size();
  std::vector<Prepared> prepared(P);
  auto prepare_needed = [&]() {
    for (const auto& r : todo)
      if (!prepared[r.problem].problem) prepared[r.problem] = prepare_problem(suite, suite.problems[r.problem], dir, opt.jobs);
  };
  prepare_needed();
  // 2. Claim the shard; from here no other process writes runs of it.
  ShardWriter writer(dir, opt.shard, opt.shards, record);
  todo = runs_to_do(all, opt, writer.recorded(), sum);
  refuse_recorded_without_resume(opt, sum);
  prepare_needed();  // only if a run file vanished in between
  for (const auto& p : prepared) write_cache(p);
  if (progress) {
    Progress start;
    start.total = static_cast<int>(todo.size());
    start.skipped = sum.skipped;
    progress(start);
  }
  std::mutex mu;
  std::atomic<int> finished{0}, invalid{0};
  std::atomic<bool> failed{false};
  std::string write_error;
  const std::string host = hostname();
  auto run_one = [&](int i, int /*thread*/) {
    if (failed) return;
    const RunSpec& r = todo[i];
    const Prepared& prep = prepared[r.problem];
    nlohmann::json line = describe_run(suite, r, prep, best_known, host);
    if (!add_result(line, *prep.problem, r, suite.solvers[r.solver], suite.time_limit)) ++invalid;
    // File names and messages are bytes, not always UTF-8: replace what is not, never throw.
    const std::string text = line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
    std::lock_guard<std::mutex> lock(mu);
    if (failed) return;
    try {
      writer.append(text);
    } catch (const InputError& e) {
      write_error = e.what();
      failed = true;
      return;
    }
    const int f = ++finished;
    if (progress) {
      Progress pg;
      pg.done = f;
      pg.total = static_cast<int>(todo.size());
      pg.skipped = sum.skipped;
      pg.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      pg.eta = pg.elapsed / f * (pg.total - f);
      pg.last = r.key;
      progress(pg);
    }
  };
  parallel_for(static_cast<int>(todo.size()), opt.jobs, run_one, [](int) {});
  if (failed) throw InputError(write_error);
  sum.ran = finished;
  sum.invalid = invalid;
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  sum.output = writer.file().string();
  return sum;
}

}  // namespace polymtsp::bench
