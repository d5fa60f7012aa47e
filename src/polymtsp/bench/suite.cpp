#include "polymtsp/bench/suite.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <set>
#include <string_view>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/io/map_file.hpp"
#include "polymtsp/problem/json_fields.hpp"
#include "polymtsp/problem/problem.hpp"
#include "polymtsp/solvers/registry.hpp"

namespace polymtsp::bench {

namespace fs = std::filesystem;

std::string RunSpec::id() const { return key; }

namespace {

// FNV-1a, 64 bits: a portable hash of a string (seeds, suite fingerprints, sensing keys).
uint64_t fnv1a64(std::string_view text) {
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

// 16 hex digits of fnv1a64: of bytes (a file's content), or of compact JSON (fingerprints, keys).
std::string bytes_hash_hex(std::string_view bytes) { return fmt::format("{:016x}", fnv1a64(bytes)); }

std::string hash_hex(const nlohmann::json& j) {
  return bytes_hash_hex(j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
}

}  // namespace

uint64_t derive_seed(uint64_t base, const std::string& key) {
  const uint64_t h = fnv1a64(key);
  uint64_t z = base + 0x9e3779b97f4a7c15ULL * (h | 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return (z ^ (z >> 31)) & 0x7fffffffffffffffULL;  // < 2^63: fits every JSON reader's int64
}

uint64_t sensing_seed(uint64_t base_seed, const std::string& problem_name) {
  return derive_seed(base_seed, "sense|" + problem_name);
}

std::pair<int, int> parse_shard(const std::string& t) {
  // The whole text must be I '/' N: sscanf's "%d%c%d" took "1/1junk" and " 1/2". from_chars
  // takes no blanks or '+', and fails on values past int.
  int i = 0, n = 0;
  const char* const end = t.data() + t.size();
  auto [slash, e1] = std::from_chars(t.data(), end, i);
  bool ok = e1 == std::errc() && slash != end && *slash == '/';
  if (ok) {
    auto [rest, e2] = std::from_chars(slash + 1, end, n);
    ok = e2 == std::errc() && rest == end;
  }
  if (!ok || n < 1 || i < 1 || i > n) throw InputError(fmt::format("bad --shard '{}': expected I/N with 1 <= I <= N", t));
  return {i, n};
}

const std::vector<int>& problem_ks(const Suite& s, const ProblemSpec& p) { return p.k.empty() ? s.k : p.k; }

namespace {

// Non-throwing existence test: odd paths (too long, bad characters) are "missing", not a crash.
bool file_exists(const std::string& p) {
  std::error_code ec;
  return fs::is_regular_file(fs::path(p), ec) && !ec;
}

// Limits that keep a typo from asking for billions of runs (enumerate_runs would exhaust memory).
constexpr int kMaxTrials = 1'000'000;
constexpr int kMaxK = 1'000'000;
constexpr size_t kMaxRuns = 1'000'000;  // the paper suite has 3200; enumerating 10^6 takes ~90 MB

// The k values and trial count of solver v on problem p (empty k list: v skips p's set).
const std::vector<int>& cell_ks(const Suite& s, const ProblemSpec& p, const SolverSpec& v) {
  static const std::vector<int> none;
  if (!v.sets.empty() && std::find(v.sets.begin(), v.sets.end(), p.set) == v.sets.end()) return none;
  return problem_ks(s, p);
}
int cell_trials(const Suite& s, const SolverSpec& v) { return v.trials.value_or(s.trials); }
}  // namespace

std::vector<std::pair<std::string, nlohmann::json>> problem_solvers(const Suite& s, const ProblemSpec& p) {
  std::vector<std::pair<std::string, nlohmann::json>> out;
  for (const SolverSpec& v : s.solvers)
    if (!cell_ks(s, p, v).empty()) out.emplace_back(v.solver, v.params);
  return out;
}

namespace {

std::vector<int> k_list(const nlohmann::json& j, const std::string& where) {
  std::vector<int> out;
  const std::string what = where + ": k";
  if (j.is_array())
    for (const auto& v : j) out.push_back(json_int(v, what, 1, kMaxK));
  else if (j.is_number())
    out.push_back(json_int(j, what, 1, kMaxK));
  else
    throw InputError(fmt::format("{}: k must be an integer or a list of integers", where));
  if (out.empty()) throw InputError(fmt::format("{}: empty k list", where));
  // A repeated k would give two runs the same key: one would count as done when the other is.
  for (size_t a = 0; a < out.size(); ++a)
    if (std::find(out.begin(), out.begin() + a, out[a]) != out.begin() + a)
      throw InputError(fmt::format("{}: k {} is listed twice", where, out[a]));
  return out;
}

// Problem and solver names become file names (OUT/problems/NAME.txt, the report's pictures) and
// parts of run keys "problem|solver|k|trial", so they are kept to characters safe in both: no
// '/', no "..", no '|', nothing a shell or another file system would misread.
void check_name(const std::string& name, const std::string& what, const std::string& path) {
  constexpr size_t kMaxName = 100;
  bool ok = !name.empty() && name.size() <= kMaxName && name[0] != '.';
  for (const char c : name)
    ok = ok && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '+' ||
                c == '-');
  if (!ok)
    throw InputError(
        fmt::format("{}: {} '{}' is not allowed: names become file names and run keys, so use 1 to {} letters, "
                    "digits, '.', '_', '+' or '-', not starting with '.'",
                    path, what, name, kMaxName));
}

// The depot rule is only applied when the problem is loaded; its syntax is checked here so a typo
// is refused before the output folder exists.
void check_depot(const std::string& depot, const std::string& where) {
  if (depot.empty()) return;
  problem::ProblemOptions po;
  try {
    problem::parse_depot(depot, po);
  } catch (const InputError& e) {
    // parse_depot words its message for the command line's --depot; here the field is "depot".
    std::string msg = e.what();
    for (size_t at; (at = msg.find("--depot")) != std::string::npos;) msg.erase(at, 2);
    throw InputError(fmt::format("{}: {}", where, msg));
  }
}

// Every name in a solver's `sets` must be the set of some problem: a typo would silently drop
// that solver's runs on the set (or all of them).
void check_sets(const Suite& s, const std::string& path) {
  std::set<std::string> known;
  for (const auto& p : s.problems) known.insert(p.set);
  for (const auto& v : s.solvers)
    for (const auto& name : v.sets)
      if (!known.count(name)) {
        std::vector<std::string> quoted;
        for (const auto& k : known) quoted.push_back("'" + k + "'");
        throw InputError(fmt::format("{}: solver '{}': set '{}' is not the set of any problem (the problems' sets: {})", path,
                                     v.name, name, fmt::join(quoted, ", ")));
      }
}

// What a problem entry leaves to its file, settled once when the suite is read: the robot radius
// (the file's ROBOT_RADIUS, as `polymtsp solve` takes it) and, for a sensed problem, the seed and
// the key of its cities (ProblemSpec::sensing_key). A file that does not parse is refused here.
void resolve_from_file(ProblemSpec& p, uint64_t base_seed, const std::string& where) {
  try {
    if (!p.robot_radius) p.robot_radius = io::read_map_file(p.path).robot_radius;
    if (!p.range) return;
    p.sensing_seed = sensing_seed(base_seed, p.name);
    p.sensing_key = hash_hex(nlohmann::json{{"map", bytes_hash_hex(io::read_text_file(p.path))},
                                            {"range", *p.range},
                                            {"robot_radius", *p.robot_radius},
                                            {"seed", p.sensing_seed}});
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", where, e.what()));
  }
}

void only_keys(const nlohmann::json& j, std::initializer_list<const char*> allowed, const std::string& where) {
  if (const auto key = unknown_key(j, allowed)) throw InputError(fmt::format("{}: unknown key '{}'", where, *key));
}

}  // namespace

Suite load_suite(const std::string& path) {
  return parse_suite_text(io::read_text_file(path), path, fs::absolute(fs::path(path)).parent_path().string());
}

namespace {

// Relative paths in a suite are relative to its folder.
std::string resolve_path(const fs::path& base, const std::string& p) {
  return fs::path(p).is_absolute() ? p : (base / p).lexically_normal().string();
}

// The entry's "fleet" (docs/BENCH.md): fleet.json's object inline. Its size is the problem's
// only k, so a "k" beside it would either repeat it or contradict it: refused either way.
void parse_fleet(ProblemSpec& p, const nlohmann::json& pj, const std::string& where) {
  const nlohmann::json& fj = pj["fleet"];
  if (!fj.is_object())
    throw InputError(fmt::format("{}: fleet must be an object {{\"robots\": [...]}} as in fleet.json (docs/FLEET.md)", where));
  if (pj.contains("k"))
    throw InputError(fmt::format("{}: give either 'k' or 'fleet' (with a fleet, k is its number of robots)", where));
  // Named "fleet" only: its points' labels ("fleet: robots[0].start") reach the runner's messages,
  // which name the problem themselves.
  try {
    p.fleet = problem::fleet_from_document(fj, "fleet");
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", where, e.what()));
  }
  p.fleet_json = fj;
  p.k = {static_cast<int>(p.fleet->robots.size())};
}

// One entry of 'problems' (names already used: `names`, extended).
ProblemSpec parse_problem(const nlohmann::json& pj, const std::string& path, const fs::path& base, uint64_t base_seed,
                          std::set<std::string>& names) {
  ProblemSpec p;
  if (!pj.is_object()) throw InputError(fmt::format("{}: every problem must be an object, got {}", path, json_describe(pj)));
  const std::string where = fmt::format("{}: problem '{}'", path, json_string(pj, "name", path + ": problem name", "?"));
  only_keys(pj, {"name", "map", "instance", "range", "depot", "robot_radius", "set", "k", "fleet", "comment"}, where);
  p.name = json_string(pj, "name", path + ": problem name");
  if (p.name.empty()) throw InputError(fmt::format("{}: every problem needs a name", path));
  check_name(p.name, "problem name", path);
  if (!names.insert(p.name).second) throw InputError(fmt::format("{}: duplicate problem name '{}'", path, p.name));
  if (pj.contains("map") == pj.contains("instance"))
    throw InputError(fmt::format("{}: give exactly one of 'map' or 'instance'", where));
  const char* file_key = pj.contains("map") ? "map" : "instance";
  p.path = resolve_path(base, json_string(pj, file_key, where + ": " + file_key));
  if (!file_exists(p.path)) throw InputError(fmt::format("{}: file {} does not exist", where, p.path));
  if (pj.contains("range")) {
    p.range = json_number(pj["range"], where + ": range");
    if (!(*p.range > 0)) throw InputError(fmt::format("{}: range must be > 0", where));
  }
  p.depot = json_string(pj, "depot", where + ": depot");
  check_depot(p.depot, where);
  if (pj.contains("robot_radius")) {
    p.robot_radius = json_number(pj["robot_radius"], where + ": robot_radius");
    if (!(*p.robot_radius >= 0)) throw InputError(fmt::format("{}: robot_radius must be >= 0", where));
  }
  p.set = json_string(pj, "set", where + ": set");
  if (pj.contains("k")) p.k = k_list(pj["k"], where);
  if (pj.contains("fleet")) parse_fleet(p, pj, where);
  resolve_from_file(p, base_seed, where);
  return p;
}

// One entry of 'solvers': a solver name, or an object (names already used: `names`, extended).
SolverSpec parse_solver(const nlohmann::json& sj, const std::string& path, std::set<std::string>& names) {
  SolverSpec v;
  if (sj.is_string()) {
    v.solver = sj.get<std::string>();
  } else if (!sj.is_object()) {
    throw InputError(fmt::format("{}: every solver must be a name or an object, got {}", path, json_describe(sj)));
  } else {
    only_keys(sj, {"name", "solver", "params", "sets", "trials", "comment"}, path + ": solver");
    v.solver = json_string(sj, "solver", path + ": solver");
    v.name = json_string(sj, "name", path + ": solver name");
    v.params = sj.value("params", nlohmann::json::object());
    if (sj.contains("sets")) {
      const std::string what = fmt::format("{}: solver '{}': sets", path, v.name.empty() ? v.solver : v.name);
      if (!sj["sets"].is_array())
        throw InputError(fmt::format("{} must be a list of set names, got {}", what, json_describe(sj["sets"])));
      for (const auto& set : sj["sets"]) {
        if (!set.is_string()) throw InputError(fmt::format("{} must be a list of set names, got {}", what, json_describe(set)));
        v.sets.push_back(set.get<std::string>());
      }
      if (v.sets.empty())
        throw InputError(fmt::format("{}: solver '{}': empty sets list (leave 'sets' out to run on every problem)", path,
                                     v.name.empty() ? v.solver : v.name));
    }
    if (sj.contains("trials"))
      v.trials = json_int(sj["trials"], fmt::format("{}: solver '{}': trials", path, v.solver), 1, kMaxTrials);
  }
  const solvers::SolverInfo* info = nullptr;
  try {
    info = &solvers::find_solver(v.solver);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", path, e.what()));
  }
  if (v.name.empty()) v.name = v.solver;
  check_name(v.name, "solver name", path);
  if (!names.insert(v.name).second) throw InputError(fmt::format("{}: duplicate solver name '{}'", path, v.name));
  try {
    solvers::resolve_params(*info, v.params);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: solver '{}': {}", path, v.name, e.what()));
  }
  return v;
}

// Counted before enumerate_runs allocates: problems x solvers x k x trials can multiply up.
// Counted in double so that even absurd products cannot wrap around.
void check_run_count(const Suite& s, const std::string& path) {
  double runs = 0;
  for (const auto& p : s.problems)
    for (const auto& v : s.solvers) runs += static_cast<double>(cell_ks(s, p, v).size()) * cell_trials(s, v);
  if (runs > static_cast<double>(kMaxRuns))
    throw InputError(fmt::format("{}: {:.0f} runs is more than the limit of {}; split the suite", path, runs, kMaxRuns));
}

}  // namespace

Suite parse_suite_text(const std::string& text, const std::string& path, const std::string& base_dir) {
  nlohmann::json j;
  try {
    j = parse_json_document(text);
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", path, e.what()));
  }
  if (!j.is_object()) throw InputError(fmt::format("{}: a suite is a JSON object", path));
  const fs::path base(base_dir);
  Suite s;
  s.source = path;
  try {
    only_keys(j, {"name", "base_seed", "trials", "k", "time_limit", "problems", "solvers", "best_known_csv", "comment"}, path);
    s.name = json_string(j, "name", path + ": name", fs::path(path).stem().string());
    if (j.contains("name")) check_name(s.name, "suite name", path);  // the default, the file's stem, is any name
    if (j.contains("base_seed")) s.base_seed = json_uint64(j["base_seed"], path + ": base_seed");
    if (j.contains("trials")) s.trials = json_int(j["trials"], path + ": trials", 1, kMaxTrials);
    s.k = k_list(j.value("k", nlohmann::json(3)), path);
    if (j.contains("time_limit")) s.time_limit = json_number(j["time_limit"], path + ": time_limit");
    if (!(s.time_limit > 0)) throw InputError(fmt::format("{}: time_limit must be > 0", path));
    if (j.contains("best_known_csv")) {
      s.best_known_csv = resolve_path(base, json_string(j, "best_known_csv", path + ": best_known_csv"));
      if (!file_exists(s.best_known_csv))
        throw InputError(fmt::format("{}: best_known_csv {} does not exist", path, s.best_known_csv));
    }
    if (!j.contains("problems") || !j["problems"].is_array() || j["problems"].empty())
      throw InputError(fmt::format("{}: needs a non-empty 'problems' list", path));
    std::set<std::string> names;
    for (const auto& pj : j["problems"]) s.problems.push_back(parse_problem(pj, path, base, s.base_seed, names));
    if (!j.contains("solvers") || !j["solvers"].is_array() || j["solvers"].empty())
      throw InputError(fmt::format("{}: needs a non-empty 'solvers' list", path));
    std::set<std::string> snames;
    for (const auto& sj : j["solvers"]) s.solvers.push_back(parse_solver(sj, path, snames));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: bad suite ({})", path, e.what()));
  }
  check_sets(s, path);
  check_run_count(s, path);
  return s;
}

namespace {

// What decides the results of a problem's runs: not its set label or k list, not its folder.
// The radius is the one the runs use (resolved from the file when the suite leaves it out); a
// sensed problem adds the key of its cities.
nlohmann::json problem_identity(const ProblemSpec& p) {
  nlohmann::json j = {{"name", p.name},
                      {"file", fs::path(p.path).filename().string()},
                      {"range", p.range ? nlohmann::json(*p.range) : nlohmann::json()},
                      {"depot", p.depot},
                      {"robot_radius", p.robot_radius ? nlohmann::json(*p.robot_radius) : nlohmann::json()}};
  if (p.range) j["sensing"] = p.sensing_key;
  if (p.fleet) j["fleet"] = p.fleet_json;  // only with one: cells recorded before fleets keep their fingerprints
  return j;
}

// What decides the results of a solver's runs: not the sets it runs on or its trial count.
nlohmann::json solver_identity(const SolverSpec& v) { return {{"name", v.name}, {"solver", v.solver}, {"params", v.params}}; }

}  // namespace

nlohmann::json suite_identity(const Suite& s) {
  nlohmann::json problems = nlohmann::json::array(), solvers = nlohmann::json::array();
  for (const auto& p : s.problems) {
    auto j = problem_identity(p);
    j["set"] = p.set;
    j["k"] = p.k;
    problems.push_back(j);
  }
  for (const auto& v : s.solvers) {
    auto j = solver_identity(v);
    j["sets"] = v.sets;
    j["trials"] = v.trials ? nlohmann::json(*v.trials) : nlohmann::json();
    solvers.push_back(j);
  }
  return {{"base_seed", s.base_seed},   {"trials", s.trials},   {"k", s.k},
          {"time_limit", s.time_limit}, {"problems", problems}, {"solvers", solvers}};
}

std::string suite_fingerprint(const Suite& s) { return hash_hex(suite_identity(s)); }

std::map<std::string, std::string> cell_fingerprints(const Suite& s) {
  std::map<std::string, std::string> cells;
  for (const auto& p : s.problems)
    for (const auto& v : s.solvers)
      if (!cell_ks(s, p, v).empty())
        cells[p.name + "|" + v.name] = hash_hex({{"problem", problem_identity(p)},
                                                 {"solver", solver_identity(v)},
                                                 {"base_seed", s.base_seed},
                                                 {"time_limit", s.time_limit}});
  return cells;
}

std::vector<RunSpec> enumerate_runs(const Suite& s) {
  std::vector<RunSpec> out;
  for (size_t p = 0; p < s.problems.size(); ++p) {
    for (size_t v = 0; v < s.solvers.size(); ++v) {
      const auto& sv = s.solvers[v];
      const int trials = cell_trials(s, sv);
      for (int k : cell_ks(s, s.problems[p], sv))
        for (int t = 0; t < trials; ++t) {
          RunSpec r{static_cast<int>(p), static_cast<int>(v), k, t, 0, {}};
          r.key = fmt::format("{}|{}|{}|{}", s.problems[p].name, sv.name, k, t);
          r.seed = derive_seed(s.base_seed, r.key);
          out.push_back(r);
        }
    }
  }
  return out;
}

}  // namespace polymtsp::bench
