// Improvement traces (issue 15 item 5): what every solver records, how a run line stores it, the
// time-to-target computation against hand-worked values, and bench-report's time-to-target files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "polymtsp/bench/report.hpp"
#include "polymtsp/bench/run_store.hpp"
#include "polymtsp/bench/time_to_target.hpp"
#include "polymtsp/plan.hpp"

using namespace polymtsp;
namespace fs = std::filesystem;
using solvers::TracePoint;

namespace {

// A random Euclidean instance (uniform in a 1000 x 1000 square).
const Problem& instance60() {
  static const Problem pr = [] {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0, 1000);
    std::vector<geometry::Point> cities(60);
    for (auto& c : cities) c = {u(rng), u(rng)};
    return Problem::from_points(cities);
  }();
  return pr;
}

// The solvers' deterministic budgets, small enough for a fast test.
Plan run(const std::string& solver, uint64_t seed) {
  PlanRequest rq;
  rq.solver = solver;
  rq.robots = 3;
  rq.seed = seed;
  if (solver == "hgs") rq.params = {{"iterations", 60}, {"seed_solver", "som-cc+genius"}};
  return plan(instance60(), rq);
}

std::vector<double> objectives(const std::vector<TracePoint>& t) {
  std::vector<double> out;
  for (const auto& p : t) out.push_back(p.objective);
  return out;
}

class SolverTrace : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(SolverTrace, DecreasesOverTimeAndEndsAtTheResult) {
  const Plan p = run(GetParam(), 3);
  ASSERT_TRUE(p.feasible);
  ASSERT_FALSE(p.trace.empty());
  for (size_t i = 1; i < p.trace.size(); ++i) {
    EXPECT_LT(p.trace[i].objective, p.trace[i - 1].objective) << i;
    EXPECT_GE(p.trace[i].t, p.trace[i - 1].t) << i;
  }
  EXPECT_GE(p.trace.front().t, 0);
  EXPECT_EQ(p.trace.back().objective, p.max_time);  // exactly: the plan's own value
  EXPECT_LE(p.trace.back().t, p.time_s);
  // Search solvers record their improvements, not just the final point.
  if (GetParam() != "som-cc") {
    EXPECT_GE(p.trace.size(), 2u) << GetParam();
  }
}

TEST_P(SolverTrace, ObjectivesAreDeterministicPerSeed) {
  const Plan a = run(GetParam(), 5), b = run(GetParam(), 5);
  EXPECT_EQ(objectives(a.trace), objectives(b.trace));
}

INSTANTIATE_TEST_SUITE_P(Solvers, SolverTrace, ::testing::Values("hgs", "genius-fast", "som-cc+genius", "som-cc"),
                         [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             if (c == '-' || c == '+') c = '_';
                           return s;
                         });

TEST(Trace, KeepsOnlyImprovementsAndStaysBounded) {
  solvers::Trace t;
  t.record(0.1, 10);
  t.record(0.2, 10);  // not better
  t.record(0.3, 11);  // worse
  t.record(0.4, 9);
  EXPECT_EQ(t.points(), (std::vector<TracePoint>{{0.1, 10}, {0.4, 9}}));
  solvers::Trace big;
  const int n = 5 * static_cast<int>(solvers::Trace::kMaxPoints);
  for (int i = 0; i < n; ++i) big.record(i, n - i);
  EXPECT_LE(big.points().size(), solvers::Trace::kMaxPoints);
  EXPECT_EQ(big.points().front(), (TracePoint{0, static_cast<double>(n)}));
  EXPECT_EQ(big.points().back(), (TracePoint{static_cast<double>(n - 1), 1}));
}

TEST(Trace, FinishEndsAtTheExactFinalValue) {
  solvers::Trace t;
  t.record(1, 30);
  t.record(2, 20.0000001);  // the solver's float rounding of the final plan
  // Within the tolerance: that point becomes the final value, at the time it was found.
  EXPECT_EQ(solvers::finish_trace(t, 20, true, 5), (std::vector<TracePoint>{{1, 30}, {2, 20}}));
  // Better than anything recorded: appended at the end of the solve.
  EXPECT_EQ(solvers::finish_trace(t, 15, true, 5), (std::vector<TracePoint>{{1, 30}, {2, 20.0000001}, {5, 15}}));
  // Worse than the last recorded point (a repair made it longer): points below it are dropped.
  EXPECT_EQ(solvers::finish_trace(t, 25, true, 5), (std::vector<TracePoint>{{1, 30}, {5, 25}}));
  // An infeasible plan adds no point.
  EXPECT_EQ(solvers::finish_trace(t, 15, false, 5), t.points());
}

TEST(RunRecord, TraceRoundTripAndOldLines) {
  const std::vector<TracePoint> tr = {{0.001, 100.5}, {0.25, 99.125}, {1.5, 98}};
  nlohmann::json line = {{"key", "a|s|2|0"}};
  EXPECT_TRUE(bench::trace_from_json(line, "f:1").empty());  // written before traces existed
  line["trace"] = bench::trace_json(tr);
  const nlohmann::json back = nlohmann::json::parse(line.dump());
  EXPECT_EQ(bench::trace_from_json(back, "f:1"), tr);
  line["trace"] = nlohmann::json::array();
  EXPECT_TRUE(bench::trace_from_json(line, "f:1").empty());
}

TEST(RunRecord, MalformedTracesAreRefusedNamingFileLineAndField) {
  auto error_of = [](const std::string& trace) {
    try {
      bench::trace_from_json(nlohmann::json::parse(R"({"trace": )" + trace + "}"), "runs.jsonl:4");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error_of("3"), "runs.jsonl:4: trace: must be an array of [t, L] pairs");
  EXPECT_EQ(error_of("[[0, 5], [1]]"), "runs.jsonl:4: trace: point 2 must be [t, L] with two numbers");
  EXPECT_EQ(error_of(R"([[0, "5"]])"), "runs.jsonl:4: trace: point 1 must be [t, L] with two numbers");
  EXPECT_EQ(error_of("[[-1, 5]]"), "runs.jsonl:4: trace: point 1: time must be a finite number >= 0");
  EXPECT_EQ(error_of("[[0, -1]]"), "runs.jsonl:4: trace: point 1: objective must be a finite number >= 0");
  EXPECT_EQ(error_of("[[0, 0]]"), "");  // all goals at the start: what the bench writes, it reads
  EXPECT_EQ(error_of("[[2, 5], [1, 4]]"), "runs.jsonl:4: trace: point 2: time goes back");
  EXPECT_EQ(error_of("[[1, 5], [2, 5]]"), "runs.jsonl:4: trace: point 2: objective does not decrease");
  EXPECT_EQ(error_of("[[1, 5], [2, 4]]"), "");
}

TEST(TimeToTarget, HandWorkedRuns) {
  // Problem "a" (k = 2) has a best-known value 100: targets 101 (1 %) and 105 (5 %).
  // Problem "b" (k = 3) has none: its reference is the best of any run, 50 (run y/1):
  // targets 50.5 and 52.5.
  const std::vector<bench::TraceRun> runs = {
      {"a", "x", 2, 0, 100.0, {{0.5, 120}, {1.0, 104}, {3.0, 100.9}}},  // 5 % at 1.0, 1 % at 3.0
      {"a", "x", 2, 1, 100.0, {{0.2, 110}}},                            // neither
      {"a", "y", 2, 0, 100.0, {{0.1, 105}, {0.4, 101}}},                // 5 % at 0.1 (105 <= 105), 1 % at 0.4
      {"b", "x", 3, 0, std::nullopt, {{1, 60}, {2, 52}}},               // 5 % at 2, 1 % never
      {"b", "y", 3, 1, std::nullopt, {{0.3, 51}, {0.6, 50}}},           // 5 % at 0.3, 1 % at 0.6
  };
  const auto rows = bench::time_to_target(runs, {1, 5});
  ASSERT_EQ(rows.size(), 10u);
  auto at = [&](size_t run, double pct) {
    for (const auto& r : rows)
      if (r.problem == runs[run].problem && r.solver == runs[run].solver && r.trial == runs[run].trial && r.percent == pct)
        return r;
    ADD_FAILURE() << run << " " << pct;
    return bench::TargetTime{};
  };
  EXPECT_EQ(at(0, 5).time, 1.0);
  EXPECT_EQ(at(0, 1).time, 3.0);
  EXPECT_EQ(at(1, 5).time, std::nullopt);
  EXPECT_EQ(at(1, 1).time, std::nullopt);
  EXPECT_EQ(at(2, 5).time, 0.1);
  EXPECT_EQ(at(2, 1).time, 0.4);
  EXPECT_EQ(at(3, 5).time, 2.0);
  EXPECT_EQ(at(3, 1).time, std::nullopt);
  EXPECT_EQ(at(4, 5).time, 0.3);
  EXPECT_EQ(at(4, 1).time, 0.6);
  EXPECT_TRUE(at(0, 1).best_known);
  EXPECT_DOUBLE_EQ(at(0, 1).target, 101);
  EXPECT_FALSE(at(3, 1).best_known);
  EXPECT_DOUBLE_EQ(at(3, 1).reference, 50);
  EXPECT_DOUBLE_EQ(at(3, 5).target, 52.5);
  // Solver x: 3 runs, 5 % reached at 1.0 and 2.0; solver y: 2 runs, at 0.1 and 0.3.
  const auto e5 = bench::target_ecdfs(rows, 5);
  ASSERT_EQ(e5.size(), 2u);
  EXPECT_EQ(e5[0].solver, "x");
  EXPECT_EQ(e5[0].runs, 3);
  EXPECT_EQ(e5[0].times, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(e5[1].solver, "y");
  EXPECT_EQ(e5[1].runs, 2);
  EXPECT_EQ(e5[1].times, (std::vector<double>{0.1, 0.3}));
  const std::string csv = bench::time_to_target_csv(rows);
  EXPECT_NE(csv.find("\na,2,x,1,100,best_known,101,0,3.000000\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nb,3,x,1,50,best_run,50.5,0,\n"), std::string::npos) << csv;
}

TEST(TimeToTarget, ReportWritesTheCsvAndAPngChartAndReadsOldLines) {
  const fs::path dir = fs::temp_directory_path() / ("polymtsp_ttt_report_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "runs");
  {
    std::ofstream f(dir / "runs" / "runs.jsonl");
    auto line = [](const std::string& solver, int trial, const std::string& trace) {
      return R"({"key":"a|)" + solver + "|2|" + std::to_string(trial) + R"(","problem":"a","solver":")" + solver +
             R"(","k":2,"n":5,"trial":)" + std::to_string(trial) +
             R"(,"valid":true,"L":100.9,"CE":150,"CQ":0.1,"time_s":3,"best_known":100)" + trace + "}\n";
    };
    f << line("x", 0, R"(,"trace":[[0.5,120],[1.0,104],[3.0,100.9]])") << line("y", 0, R"(,"trace":[[0.1,105],[0.4,101]])")
      << line("old", 0, "");  // written before traces existed: read, left out of the curves
  }
  bench::ReportOptions ro;
  ro.dirs = {(dir / "runs").string()};
  ro.out = (dir / "report").string();
  ro.pictures = false;
  EXPECT_EQ(bench::write_report(ro).runs, 3);
  std::ifstream csv(dir / "report" / "time_to_target.csv");
  std::string header, row;
  std::getline(csv, header);
  int rows = 0;
  while (std::getline(csv, row)) {
    ++rows;
    EXPECT_EQ(row.find(",old,"), std::string::npos) << row;
  }
  EXPECT_EQ(rows, 2 * static_cast<int>(bench::kTargetPercents.size()));
  std::ifstream png(dir / "report" / "time_to_target_1pct.png", std::ios::binary);
  std::string head(8, '\0');
  png.read(head.data(), 8);
  EXPECT_EQ(head, std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_GT(fs::file_size(dir / "report" / "time_to_target_1pct.png"), 1000u);
  EXPECT_TRUE(fs::exists(dir / "report" / "time_to_target_5pct.svg"));
  fs::remove_all(dir);
}
