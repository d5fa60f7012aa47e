// Suite files and solver parameters: strict number reading, limits, run enumeration and seeds.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <climits>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "polymtsp/bench/report.hpp"
#include "polymtsp/bench/run_store.hpp"
#include "polymtsp/bench/runner.hpp"
#include "polymtsp/bench/suite.hpp"
#include "polymtsp/geometry/error.hpp"
#include "polymtsp/io/load_problem.hpp"
#include "polymtsp/io/map_file.hpp"
#include "polymtsp/io/map_writer.hpp"
#include "polymtsp/plan.hpp"
#include "polymtsp/problem/json_fields.hpp"
#include "polymtsp/problem/problem.hpp"
#include "polymtsp/problem/solution.hpp"

namespace pb = polymtsp::bench;
using nlohmann::json;

namespace {

// A suite over the shipped warehouse map; `extra` is spliced into the top-level object.
std::string suite_text(const std::string& extra, const std::string& solvers = R"(["som-cc", "genius-fast"])") {
  return R"({"problems": [{"name": "w", "map": "data/warehouse.txt", "range": 5},
                          {"name": "v", "map": "data/random40.txt", "set": "big", "k": [2]}],
             "solvers": )" +
         solvers + (extra.empty() ? "" : ", " + extra) + "}";
}

pb::Suite parse(const std::string& text) { return pb::parse_suite_text(text, "t.json", POLYMTSP_SOURCE_DIR); }

// The InputError message of f(), or "" when it does not throw.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const polymtsp::InputError& e) {
    return e.what();
  }
  return "";
}

namespace fs = std::filesystem;

// A fresh folder per test, removed at the end.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("polymtsp_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spit(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

pb::SuiteRecord record(const std::string& fingerprint = "00000000000000aa", const std::string& cell = "c1") {
  return {"t", "t.json", fingerprint, {{"a|s", cell}}, {"a|s|2|0", "a|s|2|1", "a|s|2|2", "a|s|2|3"}};
}

// The shipped warehouse map and cities as a MAP_POINTS file whose [INFO] says ROBOT_RADIUS=r.
fs::path warehouse_with_radius(const fs::path& dir, const std::string& r) {
  const auto m = polymtsp::io::read_map_file(POLYMTSP_SOURCE_DIR "/data/warehouse.txt");
  const fs::path f = dir / "warehouse_r.txt";
  spit(f, polymtsp::io::map_points_text(m.border, m.holes, m.cities, m.scale, {{"ROBOT_RADIUS", r}}, m.origin));
  return f;
}

// The run lines of a folder's unsharded run file, by key.
std::map<std::string, json> run_lines(const fs::path& dir) {
  std::map<std::string, json> out;
  for (const auto& l : pb::complete_lines(dir / "runs.jsonl")) {
    auto j = json::parse(l);
    out[j["key"]] = j;
  }
  return out;
}

pb::RunnerSummary run(const pb::Suite& s, const fs::path& out, bool resume = false) {
  pb::RunnerOptions opt;
  opt.out_dir = out.string();
  opt.resume = resume;
  return pb::run_suite(s, opt, nullptr);
}

}  // namespace

TEST(JsonFields, IntegersOnlyAndWithinLimits) {
  EXPECT_EQ(polymtsp::json_int(json(7), "x", 1, 10), 7);
  EXPECT_EQ(polymtsp::json_int(json::parse("10"), "x", 1, 10), 10);
  EXPECT_THROW(polymtsp::json_int(json(11), "x", 1, 10), polymtsp::InputError);
  EXPECT_THROW(polymtsp::json_int(json(0), "x", 1, 10), polymtsp::InputError);
  EXPECT_THROW(polymtsp::json_int(json(3.0), "x", 1, 10), polymtsp::InputError);  // a float, even when whole
  EXPECT_THROW(polymtsp::json_int(json(1e300), "x", 1, 10), polymtsp::InputError);
  EXPECT_THROW(polymtsp::json_int(json(true), "x", 0, 10), polymtsp::InputError);
  EXPECT_THROW(polymtsp::json_int(json("3"), "x", 0, 10), polymtsp::InputError);
  // Values past int's range are refused, not wrapped.
  EXPECT_THROW(polymtsp::json_int(json(static_cast<int64_t>(INT_MAX) + 1), "x", 0, INT_MAX), polymtsp::InputError);
  EXPECT_THROW(polymtsp::json_int(json(static_cast<int64_t>(INT_MIN) - 1), "x", INT_MIN, 0), polymtsp::InputError);
  EXPECT_THROW(polymtsp::json_int(json::parse("18446744073709551615"), "x", 0, INT_MAX), polymtsp::InputError);
  try {
    polymtsp::json_int(json(2.5), "trials", 1, 5);
    FAIL();
  } catch (const polymtsp::InputError& e) {
    EXPECT_STREQ(e.what(), "trials must be an integer in [1, 5], got 2.5");
  }
}

TEST(JsonFields, SeedsAndNumbers) {
  EXPECT_EQ(polymtsp::json_uint64(json::parse("18446744073709551615"), "s"), UINT64_MAX);
  EXPECT_EQ(polymtsp::json_uint64(json(0), "s"), 0u);
  EXPECT_THROW(polymtsp::json_uint64(json(-1), "s"), polymtsp::InputError);
  EXPECT_THROW(polymtsp::json_uint64(json(1.5), "s"), polymtsp::InputError);
  EXPECT_DOUBLE_EQ(polymtsp::json_number(json(2), "r"), 2.0);
  EXPECT_DOUBLE_EQ(polymtsp::json_number(json(0.25), "r"), 0.25);
  EXPECT_THROW(polymtsp::json_number(json("2"), "r"), polymtsp::InputError);
  EXPECT_THROW(polymtsp::json_number(json(false), "r"), polymtsp::InputError);
}

TEST(Suite, EnumeratesEveryCellWithDistinctStableSeeds) {
  const auto s = parse(suite_text(R"("k": [2, 3], "trials": 3, "base_seed": 42)"));
  const auto runs = pb::enumerate_runs(s);
  // w: 2 solvers x k {2, 3} x 3 trials; v: 2 solvers x k {2} x 3 trials.
  ASSERT_EQ(runs.size(), 12u + 6u);
  std::set<std::string> keys;
  std::set<uint64_t> seeds;
  for (const auto& r : runs) {
    keys.insert(r.key);
    seeds.insert(r.seed);
    EXPECT_EQ(r.seed, pb::derive_seed(42, r.key));
  }
  EXPECT_EQ(keys.size(), runs.size());
  EXPECT_EQ(seeds.size(), runs.size());
  // The same suite gives the same runs; another base seed gives other seeds.
  const auto again = pb::enumerate_runs(parse(suite_text(R"("k": [2, 3], "trials": 3, "base_seed": 42)")));
  ASSERT_EQ(again.size(), runs.size());
  for (size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(again[i].seed, runs[i].seed);
  EXPECT_NE(pb::enumerate_runs(parse(suite_text(R"("k": [2, 3], "trials": 3, "base_seed": 43)")))[0].seed, runs[0].seed);
}

TEST(Suite, SolverSetsAndTrialsRestrictTheRuns) {
  const auto s =
      parse(suite_text(R"("k": 3, "trials": 2)", R"(["som-cc", {"solver": "genius-quality", "sets": ["big"], "trials": 1}])"));
  const auto runs = pb::enumerate_runs(s);
  // som-cc: w (k 3) and v (k 2), 2 trials each; genius-quality only on v, 1 trial.
  EXPECT_EQ(runs.size(), 2u + 2u + 1u);
}

TEST(Suite, RefusesBadNumbersBeforeRunning) {
  for (const char* extra : {R"("trials": 1e300)", R"("trials": 2.0)", R"("trials": true)", R"("trials": 0)",
                            R"("trials": 1000001)", R"("k": [3, 2.5])", R"("k": 0)", R"("k": "3")", R"("k": [])",
                            R"("base_seed": -1)", R"("base_seed": 1.5)", R"("time_limit": 0)", R"("time_limit": "1")"})
    EXPECT_THROW(parse(suite_text(extra)), polymtsp::InputError) << extra;
  for (const char* solvers :
       {R"([{"solver": "genius-fast", "params": {"p": 1e300}}])", R"([{"solver": "genius-fast", "params": {"p": 0}}])",
        R"([{"solver": "genius-fast", "params": {"tmax": -1}}])", R"([{"solver": "som-cc", "params": {"p": 5}}])",
        R"([{"solver": "som-cc", "params": {"ring_refresh": "never"}}])", R"([{"solver": "som-cc", "params": 3}])",
        R"([{"solver": "som-cc", "trials": 1e10}])", R"(["lkh"])"})
    EXPECT_THROW(parse(suite_text("", solvers)), polymtsp::InputError) << solvers;
  // The total-run limit (10^6) is checked before enumerating: 10^5 trials with 9 k on w and 1 on v
  // is exactly the limit and allowed, one k more is refused.
  EXPECT_NO_THROW(parse(suite_text(R"("k": [2, 3, 4, 5, 6, 7, 8, 9, 10], "trials": 100000)", R"(["som-cc"])")));
  EXPECT_THROW(parse(suite_text(R"("k": [2, 3, 4, 5, 6, 7, 8, 9, 10, 11], "trials": 100000)", R"(["som-cc"])")),
               polymtsp::InputError);
  // The same suite with fewer trials is fine.
  EXPECT_NO_THROW(parse(suite_text(R"("k": [2, 3, 4, 5, 6, 7, 8, 9, 10], "trials": 100)", R"(["som-cc"])")));
  // A fleet value nested as deep went through dump() on its way to the fleet reader.
  try {
    parse(R"({"problems": [{"name": "w", "map": "data/warehouse.txt", "range": 5, "fleet": {"robots": [{"speed": )" +
          std::string(100000, '[') + std::string(100000, ']') + R"(}]}}], "solvers": ["som-cc"]})");
    ADD_FAILURE() << "deep fleet accepted";
  } catch (const polymtsp::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "t.json: nests arrays and objects more than 64 levels deep");
  }
  // k nested 10^5 deep overflowed the stack while the message printed it; now one short line.
  try {
    parse(suite_text(R"("k": )" + std::string(100000, '[') + std::string(100000, ']')));
    ADD_FAILURE() << "deep k accepted";
  } catch (const polymtsp::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "t.json: nests arrays and objects more than 64 levels deep");
  }
}

TEST(Suite, ShardSpecIsExactlyIOverN) {
  EXPECT_EQ(pb::parse_shard("3/16"), std::make_pair(3, 16));
  EXPECT_EQ(pb::parse_shard("1/1"), std::make_pair(1, 1));
  for (const char* bad : {"1/1junk", " 1/2", "1/2 ", "+1/2", "1/+2", "0/2", "3/2", "1/0", "-1/2", "1/-2", "1/", "/2", "1//2",
                          "1-2", "", "1/99999999999", "99999999999/1"})
    EXPECT_EQ(error_of([&] { pb::parse_shard(bad); }), fmt::format("bad --shard '{}': expected I/N with 1 <= I <= N", bad))
        << bad;
}

TEST(Suite, RefusesRepeatedK) {
  EXPECT_EQ(error_of([] { parse(suite_text(R"("k": [2, 3, 2])")); }), "t.json: k 2 is listed twice");
  EXPECT_EQ(error_of([] {
              parse(R"({"problems": [{"name": "w", "map": "data/warehouse.txt", "k": [4, 4]}], "solvers": ["som-cc"]})");
            }),
            "t.json: problem 'w': k 4 is listed twice");
}

TEST(Suite, SolverSetsMustNameProblemSets) {
  EXPECT_EQ(error_of([] { parse(suite_text("", R"([{"solver": "som-cc", "sets": ["big", "bgi"]}])")); }),
            "t.json: solver 'som-cc': set 'bgi' is not the set of any problem (the problems' sets: '', 'big')");
  EXPECT_EQ(error_of([] { parse(suite_text("", R"([{"solver": "som-cc", "name": "x", "sets": []}])")); }),
            "t.json: solver 'x': empty sets list (leave 'sets' out to run on every problem)");
  // The empty set name selects the problems without a set.
  EXPECT_EQ(pb::enumerate_runs(parse(suite_text(R"("k": 3)", R"([{"solver": "som-cc", "sets": [""]}])"))).size(), 1u);
}

TEST(Suite, DepotStringsAreCheckedWhenRead) {
  for (const char* ok : {"center", "city:0", "2.5,3"})
    EXPECT_NO_THROW(parse(fmt::format(R"({{"problems": [{{"name": "w", "map": "data/warehouse.txt", "depot": "{}"}}],
                                          "solvers": ["som-cc"]}})",
                                      ok)))
        << ok;
  EXPECT_EQ(error_of([] {
              parse(R"({"problems": [{"name": "w", "map": "data/warehouse.txt", "depot": "middle"}], "solvers": ["som-cc"]})");
            }),
            "t.json: problem 'w': bad depot 'middle': expected center, X,Y or city:I");
  EXPECT_NE(error_of([] {
              parse(R"({"problems": [{"name": "w", "map": "data/warehouse.txt", "depot": "city:x"}], "solvers": ["som-cc"]})");
            }),
            "");
}

TEST(Suite, NamesMustBeSafeAsFileNamesAndKeys) {
  const std::string rule =
      "is not allowed: names become file names and run keys, so use 1 to 100 letters, digits, '.', '_', '+' or '-', not "
      "starting with '.'";
  for (const std::string& bad :
       std::vector<std::string>{"../../x", "/tmp/x", "a/b", "..", ".hidden", "a|b", "a b", "caf\u00e9", std::string(101, 'a')})
    EXPECT_EQ(
        error_of([&] {
          parse(nlohmann::json{{"problems", {{{"name", bad}, {"map", "data/warehouse.txt"}}}}, {"solvers", {"som-cc"}}}.dump());
        }),
        fmt::format("t.json: problem name '{}' {}", bad, rule))
        << bad;
  EXPECT_EQ(error_of([] { parse(suite_text("", R"([{"solver": "som-cc", "name": "../gq"}])")); }),
            "t.json: solver name '../gq' " + rule);
  EXPECT_NO_THROW(parse(suite_text("", R"([{"solver": "som-cc", "name": "SOM-cc_v2.1+x"}])")));
}

TEST(Suite, FingerprintIgnoresFoldersButNotRuns) {
  const std::string text = suite_text(R"("k": [2, 3], "trials": 2)");
  const auto a = pb::parse_suite_text(text, "a.json", POLYMTSP_SOURCE_DIR);
  // The same suite read from elsewhere (another checkout, a cluster) has the same fingerprint.
  TempDir moved("moved");
  fs::create_directories(moved.path / "data");
  for (const char* f : {"warehouse.txt", "random40.txt"})
    fs::copy_file(fs::path(POLYMTSP_SOURCE_DIR) / "data" / f, moved.path / "data" / f);
  const auto b = pb::parse_suite_text(text, "b.json", moved.path.string());
  ASSERT_NE(b.problems[0].path, a.problems[0].path);
  EXPECT_EQ(pb::suite_fingerprint(a), pb::suite_fingerprint(b));
  EXPECT_NE(pb::suite_fingerprint(a), pb::suite_fingerprint(parse(suite_text(R"("k": [2, 3], "trials": 3)"))));
  EXPECT_NE(pb::suite_fingerprint(a), pb::suite_fingerprint(parse(suite_text(R"("k": [2, 3], "trials": 2, "base_seed": 9)"))));
  EXPECT_NE(pb::suite_fingerprint(a),
            pb::suite_fingerprint(parse(suite_text(R"("k": [2, 3], "trials": 2)", R"(["som-cc", "genius-quality"])"))));
  EXPECT_EQ(pb::suite_fingerprint(a).size(), 16u);
}

TEST(RunStore, CompleteLinesLeaveOutATornLastLine) {
  TempDir t("lines");
  spit(t.path / "runs.jsonl", "{\"key\":\"a\"}\n\n{\"key\":\"b\"}\n{\"key\":\"c\"");
  bool torn = false;
  const auto lines = pb::complete_lines(t.path / "runs.jsonl", &torn);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_TRUE(torn);
  EXPECT_EQ(pb::run_key(lines[1]), "b");
  EXPECT_EQ(pb::run_key("{\"key\": 3}"), std::nullopt);
  EXPECT_EQ(pb::run_key("{\"key\":\"x"), std::nullopt);
  EXPECT_EQ(pb::recorded_keys(t.path), (std::set<std::string>{"a", "b"}));
  EXPECT_TRUE(pb::recorded_keys(t.path / "none").empty());
}

TEST(RunStore, OneWriterPerShardAndNoOverlappingShardCounts) {
  TempDir t("writers");
  const std::string busy = (t.path / "runs-2-of-4.jsonl").string() +
                           ": another bench process is writing shard 2/4 into this folder; wait for it to end, then use --resume";
  {
    pb::ShardWriter w(t.path, 2, 4, record());
    // flock locks belong to open files, so a second claim conflicts even in the same process.
    EXPECT_EQ(error_of([&] { pb::ShardWriter again(t.path, 2, 4, record()); }), busy);
    EXPECT_EQ(error_of([&] { pb::refuse_other_writers(t.path, 2, 4); }), busy);
    // Siblings of the same count run side by side; other counts overlap and are refused.
    EXPECT_NO_THROW(pb::ShardWriter sibling(t.path, 3, 4, record()));
    const std::string overlap = (t.path / "runs-2-of-4.jsonl").string() +
                                ": being written by another bench process, whose runs overlap those of --shard 1/1; shards that "
                                "run at the same time must all use the same N";
    EXPECT_EQ(error_of([&] { pb::ShardWriter all(t.path, 1, 1, record()); }), overlap);
    w.append("{\"key\":\"a|s|2|1\"}\n");
  }
  // Once the writer is gone, anyone may resume, and sees what it wrote.
  pb::ShardWriter all(t.path, 1, 1, record());
  EXPECT_EQ(all.recorded(), (std::set<std::string>{"a|s|2|1"}));
}

TEST(RunStore, ClaimCutsOnlyItsOwnTornLine) {
  TempDir t("torn");
  spit(t.path / "runs-1-of-2.jsonl", "{\"key\":\"a|s|2|0\"}\n{\"key\":\"a|s|2|2\",\"L\":1");
  spit(t.path / "runs-2-of-2.jsonl", "{\"key\":\"a|s|2|1\"}\n{\"key\":\"a|s|2|3\",\"L\"");
  const std::string other = slurp(t.path / "runs-2-of-2.jsonl");
  pb::ShardWriter w(t.path, 1, 2, record());
  EXPECT_EQ(slurp(t.path / "runs-1-of-2.jsonl"), "{\"key\":\"a|s|2|0\"}\n");
  EXPECT_EQ(slurp(t.path / "runs-2-of-2.jsonl"), other);  // another writer's file is never rewritten
  EXPECT_EQ(w.recorded(), (std::set<std::string>{"a|s|2|0", "a|s|2|1"}));
  w.append("{\"key\":\"a|s|2|2\"}\n");
  EXPECT_EQ(slurp(t.path / "runs-1-of-2.jsonl"), "{\"key\":\"a|s|2|0\"}\n{\"key\":\"a|s|2|2\"}\n");
}

TEST(RunStore, SuiteRecordGuardsTheFolder) {
  TempDir t("record");
  { pb::ShardWriter w(t.path, 1, 1, record()); }
  auto rec = pb::read_suite_record(t.path);
  ASSERT_TRUE(rec);
  EXPECT_EQ(rec->keys, record().keys);
  EXPECT_EQ(rec->fingerprint, record().fingerprint);
  // Another suite with the same settings for the recorded cell (say, more trials) takes over.
  { pb::ShardWriter w(t.path, 1, 2, record("00000000000000bb")); }
  EXPECT_EQ(pb::read_suite_record(t.path)->fingerprint, "00000000000000bb");
  // A recorded cell with other settings is refused.
  const std::string suite_json = (t.path / "suite.json").string();
  EXPECT_EQ(error_of([&] { pb::ShardWriter w(t.path, 1, 2, record("00000000000000cc", "c2")); }),
            suite_json +
                ": the folder records runs of a|s made with other settings (problem, solver parameters, base_seed or time_limit "
                "differ in 't' from t.json): use another --out");
  // While a shard runs, writers of any other suite are refused: their slices would overlap.
  pb::ShardWriter running(t.path, 1, 2, record("00000000000000bb"));
  EXPECT_EQ(error_of([&] { pb::ShardWriter w(t.path, 2, 2, record("00000000000000dd")); }),
            suite_json +
                ": another bench process writes this folder (runs-1-of-2.jsonl) with another suite ('t' from t.json); shards "
                "that run at the same time must run the same suite");
  EXPECT_NO_THROW(pb::ShardWriter w(t.path, 2, 2, record("00000000000000bb")));
  spit(t.path / "suite.json", "{\"format\":");
  EXPECT_NE(error_of([&] { pb::read_suite_record(t.path); }).find("suite.json: not a suite record"), std::string::npos);
}

TEST(Suite, CellFingerprintsChangeOnlyWithTheCellsSettings) {
  const auto base = pb::cell_fingerprints(parse(suite_text(R"("k": [2], "trials": 2)")));
  ASSERT_EQ(base.size(), 4u);  // {w, v} x {som-cc, genius-fast}
  // More trials or k, another solver: the recorded cells keep their fingerprints.
  auto more = pb::cell_fingerprints(parse(suite_text(R"("k": [2, 3], "trials": 5)", R"(["som-cc", "genius-fast", "som-nm"])")));
  EXPECT_EQ(more.size(), 6u);
  for (const auto& [cell, fp] : base) EXPECT_EQ(more.at(cell), fp) << cell;
  // Other solver parameters change that solver's cells only; another time limit changes all.
  const auto params = pb::cell_fingerprints(
      parse(suite_text(R"("k": [2], "trials": 2)", R"(["som-cc", {"solver": "genius-fast", "params": {"p": 3}}])")));
  EXPECT_EQ(params.at("w|som-cc"), base.at("w|som-cc"));
  EXPECT_NE(params.at("w|genius-fast"), base.at("w|genius-fast"));
  const auto limit = pb::cell_fingerprints(parse(suite_text(R"("k": [2], "trials": 2, "time_limit": 5)")));
  for (const auto& [cell, fp] : base) EXPECT_NE(limit.at(cell), fp) << cell;
}

TEST(Runner, ProblemWithoutRobotRadiusPlansWithTheFilesRobotRadius) {
  TempDir t("file_radius");
  const fs::path map = warehouse_with_radius(t.path, "0.3");
  auto suite = [&](const std::string& radius) {
    return pb::parse_suite_text(fmt::format(R"({{"problems": [{{"name": "w", "map": "{0}"{1}}},
                                                            {{"name": "ws", "map": "{0}", "range": 6{1}}}],
                                                "solvers": ["genius-fast"], "k": [2]}})",
                                            map.string(), radius),
                                "t.json", t.path.string());
  };
  const auto implicit = suite("");
  ASSERT_EQ(implicit.problems[0].robot_radius, 0.3);
  // Fingerprints hold the radius used: leaving it out is the same cell as giving the file's value.
  EXPECT_EQ(pb::cell_fingerprints(implicit), pb::cell_fingerprints(suite(R"(, "robot_radius": 0.3)")));
  const auto zero = pb::cell_fingerprints(suite(R"(, "robot_radius": 0)"));
  for (const auto& [cell, fp] : pb::cell_fingerprints(implicit)) EXPECT_NE(zero.at(cell), fp) << cell;

  ASSERT_EQ(run(implicit, t.path / "out").invalid, 0);
  const auto lines = run_lines(t.path / "out");
  const json& w = lines.at("w|genius-fast|2|0");
  EXPECT_EQ(w["robot_radius"], 0.3);
  // The plan is the one `solve --robot-radius 0.3` makes (same solver and seed), not radius 0's.
  auto L = [&](double radius) {
    polymtsp::problem::ProblemOptions po;
    po.robot_radius = radius;
    const auto pr = polymtsp::io::load_problem(map.string(), po);
    polymtsp::PlanRequest rq;
    rq.solver = "genius-fast";
    rq.robots = 2;
    rq.seed = w["seed"].get<uint64_t>();
    return polymtsp::plan(pr, rq).max_length;
  };
  EXPECT_EQ(w["L"].get<double>(), L(0.3));
  EXPECT_NE(w["L"].get<double>(), L(0.0));
  // A sensed problem is sensed and planned with it too: its cities keep 0.3 from the walls.
  const json& ws = lines.at("ws|genius-fast|2|0");
  EXPECT_EQ(ws["robot_radius"], 0.3);
  const std::string cached = slurp(ws["problem_file"].get<std::string>());
  EXPECT_NE(cached.find("\nROBOT_RADIUS=0.29999999999999999\n"), std::string::npos) << cached.substr(0, 200);
}

TEST(Runner, SensingHasItsOwnSeedAndItsCacheIsKeyedByWhatDecidesTheCities) {
  const auto s = parse(suite_text(R"("k": [2])"));  // problem w is sensed with range 5
  const auto& w = s.problems[0];
  EXPECT_EQ(w.sensing_seed, pb::sensing_seed(s.base_seed, "w"));
  EXPECT_NE(w.sensing_seed, s.base_seed);
  for (const auto& r : pb::enumerate_runs(s)) EXPECT_NE(r.seed, w.sensing_seed) << r.key;
  ASSERT_EQ(w.sensing_key.size(), 16u);
  EXPECT_TRUE(s.problems[1].sensing_key.empty());  // not sensed
  // The key follows the range, the radius and the seed, not the solvers or k.
  auto key = [](const std::string& problem, const std::string& extra = "") {
    return parse(R"({"problems": [)" + problem + R"(], "solvers": ["som-cc"])" + extra + "}").problems[0].sensing_key;
  };
  const std::string p5 = R"({"name": "w", "map": "data/warehouse.txt", "range": 5})";
  EXPECT_EQ(key(p5), w.sensing_key);
  EXPECT_EQ(key(p5, R"(, "k": [4, 5], "trials": 3)"), w.sensing_key);
  EXPECT_NE(key(R"({"name": "w", "map": "data/warehouse.txt", "range": 4})"), w.sensing_key);
  EXPECT_NE(key(R"({"name": "w", "map": "data/warehouse.txt", "range": 5, "robot_radius": 0.1})"), w.sensing_key);
  EXPECT_NE(key(p5, R"(, "base_seed": 2)"), w.sensing_key);
  EXPECT_NE(key(R"({"name": "w2", "map": "data/warehouse.txt", "range": 5})"), w.sensing_key);  // its own seed
}

TEST(Runner, ResumeAfterARangeEditNeverReusesTheOldCities) {
  TempDir t("range_edit");
  const fs::path out = t.path / "out";
  auto suite = [](const std::string& problems, const std::string& solver) {
    return parse(R"({"problems": [)" + problems + R"(], "solvers": [")" + solver + R"("], "k": [2]})");
  };
  const std::string v = R"({"name": "v", "instance": "data/random40.txt"})";
  const std::string w6 = R"({"name": "w", "map": "data/warehouse.txt", "range": 6})";
  const std::string w4 = R"({"name": "w", "map": "data/warehouse.txt", "range": 4})";
  run(suite(w6 + ", " + v, "som-cc"), out);
  const std::string file6 = run_lines(out).at("w|som-cc|2|0")["problem_file"];
  // Editing the range of a recorded cell is refused by the cell check.
  EXPECT_NE(error_of([&] { run(suite(w4 + ", " + v, "som-cc"), out, true); }).find("made with other settings"),
            std::string::npos);
  // Dropping the problem, then adding it back with the new range and a new solver, passes that
  // check (no recorded cell has other settings): its cities must then be the new range's.
  run(suite(v, "som-cc"), out, true);
  run(suite(w4 + ", " + v, "genius-fast"), out, true);
  const std::string file4 = run_lines(out).at("w|genius-fast|2|0")["problem_file"];
  EXPECT_NE(file4, file6);
  EXPECT_NE(slurp(file4).find("\nSENSING_RANGE=4\n"), std::string::npos);
  EXPECT_NE(slurp(file4).find(fmt::format("\nSEED={}\n", pb::sensing_seed(1, "w"))), std::string::npos);
  EXPECT_NE(slurp(file6).find("\nSENSING_RANGE=6\n"), std::string::npos);  // the old cache is left alone
  // The same cities as in a fresh folder.
  run(suite(w4 + ", " + v, "genius-fast"), t.path / "fresh");
  EXPECT_EQ(slurp(file4), slurp(run_lines(t.path / "fresh").at("w|genius-fast|2|0")["problem_file"].get<std::string>()));
}

namespace {

// Two fleet problems on the warehouse: two robots from two corners (one open-ended at speed 2),
// and one robot from the centre depot whose battery (45 m) is below every closed tour through
// the 41 cities; `extra` is spliced into the second problem's entry.
std::string fleet_suite_text(const std::string& extra = "") {
  return R"({"problems": [
      {"name": "f", "map": "data/warehouse.txt",
       "fleet": {"robots": [{"start": [1, 1], "end": "open", "speed": 2}, {"start": [29, 1]}]}},
      {"name": "lim", "map": "data/warehouse.txt", "fleet": {"robots": [{"max_length": 45}]})" +
         extra + R"(}],
    "solvers": ["genius-fast"], "trials": 1})";
}

// The Problem of a run line's fleet, as bench-report rebuilds it.
polymtsp::problem::Problem fleet_problem(const json& line) {
  polymtsp::problem::ProblemOptions po;
  po.fleet = polymtsp::problem::fleet_from_json(line["fleet"].dump(), "line");
  return polymtsp::io::load_problem(POLYMTSP_SOURCE_DIR "/data/warehouse.txt", po);
}

// The line's tours rebuilt on `pr` (exact lengths and times, the problem's fleet).
polymtsp::problem::Solution line_solution(const polymtsp::problem::Problem& pr, const json& line) {
  std::vector<std::vector<int>> tours;
  for (const auto& t : line["tours"]) {
    tours.emplace_back();
    for (const auto& c : t) tours.back().push_back(pr.oracle_index(c.get<int>()));
  }
  return polymtsp::problem::build_solution(pr, tours);
}

}  // namespace

TEST(Suite, AFleetSetsTheProblemsKAndEntersItsFingerprint) {
  const auto s = parse(fleet_suite_text());
  ASSERT_TRUE(s.problems[0].fleet && s.problems[1].fleet);
  EXPECT_EQ(s.problems[0].k, std::vector<int>{2});
  EXPECT_EQ(s.problems[1].k, std::vector<int>{1});
  EXPECT_EQ(pb::enumerate_runs(s).size(), 2u);
  EXPECT_EQ(error_of([] { parse(fleet_suite_text(R"(, "k": [1])")); }),
            "t.json: problem 'lim': give either 'k' or 'fleet' (with a fleet, k is its number of robots)");
  // Another battery is another cell: --resume must not take the old runs for it.
  auto other = fleet_suite_text();
  other.replace(other.find("45"), 2, "46");
  const auto a = pb::cell_fingerprints(s), b = pb::cell_fingerprints(parse(other));
  EXPECT_EQ(a.at("f|genius-fast"), b.at("f|genius-fast"));
  EXPECT_NE(a.at("lim|genius-fast"), b.at("lim|genius-fast"));
}

TEST(Runner, FleetRunsRecordMaxTimeAndFeasibility) {
  TempDir t("fleet_runs");
  const auto s = parse(fleet_suite_text());
  ASSERT_EQ(run(s, t.path / "out").invalid, 0);
  const auto lines = run_lines(t.path / "out");
  for (const char* key : {"f|genius-fast|2|0", "lim|genius-fast|1|0"}) {
    const json& line = lines.at(key);
    ASSERT_TRUE(line.contains("fleet")) << key;
    const auto pr = fleet_problem(line);
    const auto sol = line_solution(pr, line);
    // The recorded objective and feasibility are those of the recorded tours.
    EXPECT_DOUBLE_EQ(line["max_time"].get<double>(), sol.max_time()) << key;
    EXPECT_DOUBLE_EQ(line["L"].get<double>(), sol.max_length()) << key;
    bool within = true;
    for (size_t r = 0; r < sol.tours.size(); ++r) within = within && sol.tours[r].length <= pr.fleet()[r].max_length;
    EXPECT_EQ(line["feasible"].get<bool>(), within) << key;
    // The trace holds feasible solutions only; a feasible plan's ends at its max_time (speeds
    // differ in f, so this is the route TIME, not L).
    const auto trace = pb::trace_from_json(line, key);
    if (within) {
      ASSERT_FALSE(trace.empty()) << key;
      EXPECT_EQ(trace.back().objective, line["max_time"].get<double>()) << key;
    } else {
      EXPECT_TRUE(trace.empty()) << key;  // lim: no plan within the battery exists
    }
  }
  // Every closed tour through the cities is longer than lim's battery (the lower bound says so),
  // yet the plan is valid, recorded as infeasible with the excess.
  const json& lim = lines.at("lim|genius-fast|1|0");
  ASSERT_GT(polymtsp::problem::lower_bound(fleet_problem(lim), 1), 45);
  EXPECT_TRUE(lim["valid"].get<bool>());
  EXPECT_FALSE(lim["feasible"].get<bool>());
  EXPECT_NE(lim["over_limit"].get<std::string>().find("exceeds its max_length 45"), std::string::npos) << lim["over_limit"];

  pb::ReportOptions ro;
  ro.dirs = {(t.path / "out").string()};
  ro.out = (t.path / "report").string();
  ro.pictures = true;  // rebuilds the problems with their fleets
  const auto sum = pb::write_report(ro);
  const std::string md = slurp(sum.markdown_path);
  EXPECT_NE(md.find("## Fleet problems"), std::string::npos);
  EXPECT_NE(md.find("| lim | 1 | genius-fast | 1 | 0 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("| f | 2 | genius-fast | 1 | 100 % |"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(t.path / "report" / "best_lim_k1.png"));

  // The best run of a fleet problem is the one with the shortest longest route TIME, not L: a
  // run of another solver with a smaller L but a larger max_time must not be shown as the best.
  json other = lines.at("f|genius-fast|2|0");
  other["key"] = "f|slowfleet|2|0";
  other["solver"] = "slowfleet";
  other["L"] = other["L"].get<double>() - 1;
  other["max_time"] = other["max_time"].get<double>() + 1;
  {
    std::ofstream add(t.path / "out" / "runs.jsonl", std::ios::app);
    add << other.dump() << "\n";
  }
  const std::string md2 = slurp(pb::write_report(ro).markdown_path);
  EXPECT_NE(md2.find("**f k=2** (genius-fast, "), std::string::npos) << md2;

  // A line whose trial is not an integer is malformed (skipped and counted), not truncated.
  EXPECT_EQ(pb::write_report(ro).malformed_lines, 0);
  json half = lines.at("f|genius-fast|2|0");
  half["key"] = "f|genius-fast|2|1.5";
  half["trial"] = 1.5;
  {
    std::ofstream add(t.path / "out" / "runs.jsonl", std::ios::app);
    add << half.dump() << "\n";
  }
  EXPECT_EQ(pb::write_report(ro).malformed_lines, 1);
}

// Folders merged by bench-report must agree on what each problem is: a run of another suite that
// reuses a problem name with other cities, another set, fleet or best-known value is refused,
// naming the problem, the field, both values and both runs (it would be mixed into one row).
TEST(Report, RefusesRunsThatDisagreeOnTheirProblem) {
  TempDir t("report_disagree");
  const auto s = parse(R"({"problems": [{"name": "v", "map": "data/random40.txt"}], "k": [2], "solvers": ["genius-fast"]})");
  ASSERT_EQ(run(s, t.path / "a").invalid, 0);
  const json line = run_lines(t.path / "a").at("v|genius-fast|2|0");
  pb::ReportOptions ro;
  ro.dirs = {(t.path / "a").string(), (t.path / "b").string()};
  ro.out = (t.path / "report").string();
  ro.pictures = false;
  spit(t.path / "b" / "runs.jsonl", "");
  EXPECT_EQ(pb::write_report(ro).runs, 1);  // an empty second folder merges
  ro.out = (t.path / "refused").string();
  struct Case {
    const char* field;
    json value;
    std::string shown;
  };
  const std::vector<Case> cases = {
      {"n", 41, "41"},
      {"set", "big", "'big'"},
      {"best_known", 100.5, "100.5"},
      {"fleet", json::parse(R"({"robots": [{"start": [0, 0]}]})"), R"({"robots":[{"start":[0,0]}]})"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.field);
    json other = line;
    other["key"] = "v|genius-fast|2|1";
    other["trial"] = 1;
    other[c.field] = c.value;
    spit(t.path / "b" / "runs.jsonl", other.dump() + "\n");
    const std::string was = std::string(c.field) == "set" ? "''" : (line.contains(c.field) ? line[c.field].dump() : "none");
    EXPECT_EQ(error_of([&] { pb::write_report(ro); }),
              fmt::format("runs of problem 'v' disagree on {}: {} in run v|genius-fast|2|0 at {}:1, {} in run "
                          "v|genius-fast|2|1 at {}:1 (folders of different suites merged?)",
                          c.field, was, (t.path / "a" / "runs.jsonl").string(), c.shown, (t.path / "b" / "runs.jsonl").string()));
  }
  // A run key names no suite, so the other suite's run may repeat the key: still refused.
  json same_key = line;
  same_key["n"] = 41;
  spit(t.path / "b" / "runs.jsonl", same_key.dump() + "\n");
  EXPECT_EQ(error_of([&] { pb::write_report(ro); }),
            fmt::format("runs of problem 'v' disagree on n: {} in run v|genius-fast|2|0 at {}:1, 41 in run "
                        "v|genius-fast|2|0 at {}:1 (folders of different suites merged?)",
                        line["n"].dump(), (t.path / "a" / "runs.jsonl").string(), (t.path / "b" / "runs.jsonl").string()));
  EXPECT_FALSE(fs::exists(t.path / "refused"));  // refused before the report folder is made
  // Values compare as numbers: a best-known 100 and 100.0 agree.
  json a100 = line, b100 = line;
  a100["best_known"] = 100;
  b100["best_known"] = 100.0;
  b100["key"] = "v|genius-fast|2|1";
  b100["trial"] = 1;
  spit(t.path / "a" / "runs.jsonl", a100.dump() + "\n");
  spit(t.path / "b" / "runs.jsonl", b100.dump() + "\n");
  EXPECT_EQ(pb::write_report(ro).runs, 2);
}
