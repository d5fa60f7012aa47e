// The contract every registered solver passes (OMPL style): run through the facade on a map and
// on a Euclidean instance, its plan is valid (every city once, collision-free paths, exact
// lengths), the same seed gives the same plan, a time limit is respected with a complete plan,
// and k = 1 and k = n work. A new solver gets these tests by its registry row alone.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "polymtsp/io/load_problem.hpp"
#include "polymtsp/plan.hpp"
#include "polymtsp/solvers/registry.hpp"

using namespace polymtsp;

namespace {

std::string source_file(const std::string& rel) { return std::string(POLYMTSP_SOURCE_DIR) + "/" + rel; }

// A random Euclidean instance (uniform in a 1000 x 1000 square), built in memory.
Problem euclidean_problem(int n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0, 1000);
  std::vector<geometry::Point> cities(n);
  for (auto& c : cities) c = {u(rng), u(rng)};  // x before y: the order is fixed
  return Problem::from_points(cities);
}

const Problem& warehouse() {
  static const Problem pr = io::load_problem(source_file("data/warehouse.txt"), {});
  return pr;
}
const Problem& small_euclidean() {
  static const Problem pr = euclidean_problem(9);
  return pr;
}

// Independent of the validator: every city other than the depot exactly once over the tours.
void expect_every_city_once(const Problem& pr, const Plan& p) {
  std::multiset<int> seen;
  for (const auto& t : p.tours) seen.insert(t.cities.begin(), t.cities.end());
  std::set<int> expected;
  for (int i = 0; i < static_cast<int>(pr.input_cities().size()); ++i)
    if (!pr.depot_is_input_city() || i != pr.depot_input_index()) expected.insert(i);
  EXPECT_EQ(seen.size(), expected.size());
  EXPECT_EQ(std::set<int>(seen.begin(), seen.end()), expected);
}

Plan run(const Problem& pr, const std::string& solver, int k, uint64_t seed, std::optional<double> limit = {}) {
  PlanRequest rq;
  rq.solver = solver;
  rq.robots = k;
  rq.seed = seed;
  rq.time_limit = limit;
  return plan(pr, rq);
}

class SolverContract : public ::testing::TestWithParam<std::string> {};

// Forwards every query to `inner` and counts the node queries (make_node, node_city,
// move_toward_city, node_node): what SolverInfo::node_queries declares.
class CountingOracle final : public paths::Oracle {
 public:
  explicit CountingOracle(const paths::Oracle& inner) : in_(inner) {}
  int city_count() const override { return in_.city_count(); }
  geometry::Point city(int i) const override { return in_.city(i); }
  double city_distance(int i, int j) const override { return in_.city_distance(i, j); }
  std::vector<geometry::Point> city_path(int i, int j) const override { return in_.city_path(i, j); }
  paths::Node make_node(geometry::Point p) const override { return ++node_queries, in_.make_node(p); }
  double node_city(const paths::Node& v, int c) const override { return ++node_queries, in_.node_city(v, c); }
  paths::Node move_toward_city(const paths::Node& v, int c, double t) const override {
    return ++node_queries, in_.move_toward_city(v, c, t);
  }
  double node_node(const paths::Node& a, const paths::Node& b) const override { return ++node_queries, in_.node_node(a, b); }
  double segment_length(geometry::Point a, geometry::Point b) const override { return in_.segment_length(a, b); }
  mutable long long node_queries = 0;

 private:
  const paths::Oracle& in_;
};

}  // namespace

// SolverInfo::node_queries is what decides whether a large map keeps the fields node queries
// read (ProblemOptions::node_queries, paths::FieldLayout::Paths): a run it declares free of them
// must ask none, and one it declares asking them must ask them (else the flag wastes memory).
// Default parameters, and hgs without its SOM seed (none, or more goals than seed_max_goals) too.
TEST_P(SolverContract, AsksNodeQueriesExactlyWhenItSaysSo) {
  const solvers::SolverInfo& info = solvers::find_solver(GetParam());
  const Problem& pr = warehouse();
  std::vector<nlohmann::json> cases{nlohmann::json::object()};
  if (solvers::find_param(info, "seed_solver")) {
    cases.push_back({{"seed_solver", "none"}});
    cases.push_back({{"seed_max_goals", pr.goal_count() - 1}});  // too many goals to seed
  }
  for (const nlohmann::json& given : cases) {
    SCOPED_TRACE(given.dump());
    const solvers::ParamValues values = solvers::resolve_params(info, given);
    const bool declared = info.asks_node_queries(values, pr.goal_count());
    EXPECT_EQ(declared, solvers::any_node_queries({{info.name, given}}, pr.goal_count()));
    const CountingOracle counting(pr.oracle());
    const solvers::StopCondition stop;
    const solvers::Observer none;
    solvers::SolverContext ctx{counting, pr.scale(), pr.diagonal(), 3, 1, stop, none};
    ctx.goals = pr.goal_count();
    const solvers::SolveResult res = info.solve(ctx, values);
    EXPECT_EQ(res.tours.size(), 3u);
    if (declared)
      EXPECT_GT(counting.node_queries, 0);
    else
      EXPECT_EQ(counting.node_queries, 0);
  }
}

TEST_P(SolverContract, ValidPlanOnAMap) {
  const Plan p = run(warehouse(), GetParam(), 3, 1);
  ASSERT_TRUE(p.validation.ok()) << p.validation.detail;
  ASSERT_EQ(p.tours.size(), 3u);
  expect_every_city_once(warehouse(), p);
  double longest = 0, total = 0;
  for (const auto& t : p.tours) longest = std::max(longest, t.length), total += t.length;
  EXPECT_DOUBLE_EQ(p.max_length, longest);
  EXPECT_NEAR(p.total_length, total, 1e-9 * total);
  EXPECT_GE(p.max_length, p.lower_bound * (1 - 1e-12));
  EXPECT_EQ(p.params.size(), solvers::find_solver(GetParam()).params.size());  // every parameter recorded
}

TEST_P(SolverContract, SameSeedSamePlan) {
  const Plan a = run(warehouse(), GetParam(), 2, 7), b = run(warehouse(), GetParam(), 2, 7);
  ASSERT_EQ(a.tours.size(), b.tours.size());
  for (size_t i = 0; i < a.tours.size(); ++i) EXPECT_EQ(a.tours[i].cities, b.tours[i].cities);
  EXPECT_EQ(a.max_length, b.max_length);
  EXPECT_EQ(plan_json_text(warehouse(), a, false), plan_json_text(warehouse(), b, false));
}

TEST_P(SolverContract, OneRobotAndOneRobotPerCity) {
  const Problem& pr = small_euclidean();
  const int n = pr.size() - 1;
  for (int k : {1, n}) {
    const Plan p = run(pr, GetParam(), k, 3);
    ASSERT_TRUE(p.validation.ok()) << "k = " << k << ": " << p.validation.detail;
    expect_every_city_once(pr, p);
    EXPECT_EQ(p.tours.size(), static_cast<size_t>(k));
    EXPECT_GE(p.max_length, p.lower_bound * (1 - 1e-12));
  }
}

TEST_P(SolverContract, TimeLimitGivesACompletePlanInTime) {
  // 4000 cities: every solver needs far longer than 0.3 s here without a limit.
  static const Problem pr = euclidean_problem(4000);
  const double limit = 0.3;
  const Plan p = run(pr, GetParam(), 3, 1, limit);
  EXPECT_EQ(p.status, solvers::SolveStatus::TimeLimit);
  ASSERT_TRUE(p.validation.ok()) << p.validation.detail;
  expect_every_city_once(pr, p);
  // Generous: the overrun is the time between two polls of the clock (a loaded CI machine too).
  EXPECT_LT(p.time_s, limit + 2.0);
}

INSTANTIATE_TEST_SUITE_P(Registry, SolverContract, ::testing::ValuesIn([] {
                           std::vector<std::string> names;
                           for (const auto& s : solvers::registry()) names.push_back(s.name);
                           return names;
                         }()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(Registry, SchemaChecksEveryParameter) {
  auto check = [](const std::string& solver, const nlohmann::json& params) {
    return solvers::resolve_params(solvers::find_solver(solver), params);
  };
  EXPECT_NO_THROW(check("genius-fast", {{"p", 3}, {"q", 2}, {"tmax", 0}}));
  EXPECT_NO_THROW(check("som-cc+genius", {{"tmax", 5}}));
  EXPECT_NO_THROW(check("som-nm", {{"epochs", 10}, {"ring_refresh", "epoch"}}));
  EXPECT_THROW(check("som-nm", {{"epochs", 0}}), InputError);
  EXPECT_THROW(check("som-nm", {{"epochs", 10.0}}), InputError);  // a float, even when whole
  EXPECT_THROW(check("som-nm", {{"ring_refresh", "never"}}), InputError);
  EXPECT_THROW(check("genius-fast", nlohmann::json::array()), InputError);
  EXPECT_THROW(solvers::find_solver("nope"), InputError);
  try {
    check("genius-fast", {{"epochs", 10}});
    FAIL() << "epochs accepted for genius-fast";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "parameter 'epochs' does not apply to solver genius-fast");
  }
  // Defaults are filled in from the schema.
  const auto v = check("genius-quality", nlohmann::json::object());
  EXPECT_EQ(v.integer("p"), 14);
  EXPECT_EQ(v.integer("tmax"), 100);
}

TEST(Registry, JsonListsEverySolverAndParameter) {
  const nlohmann::json j = solvers::registry_json();
  ASSERT_EQ(j.size(), solvers::registry().size());
  for (size_t i = 0; i < j.size(); ++i) {
    const auto& s = solvers::registry()[i];
    EXPECT_EQ(j[i]["name"], s.name);
    EXPECT_FALSE(j[i]["description"].get<std::string>().empty());
    ASSERT_EQ(j[i]["params"].size(), s.params.size());
    for (const auto& p : j[i]["params"]) {
      EXPECT_TRUE(p.contains("default")) << s.name;
      if (p["type"] == "choice")
        EXPECT_FALSE(p["choices"].empty());
      else
        EXPECT_LE(p["min"].get<double>(), p["max"].get<double>());
      // The default itself passes the schema.
      EXPECT_NO_THROW(solvers::resolve_params(s, {{p["key"].get<std::string>(), p["default"]}}));
    }
  }
}

TEST(Facade, RefusesBadRequestsNamingTheField) {
  auto message = [](PlanRequest rq) {
    try {
      plan(small_euclidean(), rq);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  PlanRequest rq;
  rq.robots = 0;
  EXPECT_EQ(message(rq), "robots must be >= 1, got 0");
  rq.robots = 99;
  EXPECT_EQ(message(rq), "robots 99 exceeds the number of cities (8)");
  rq.robots = 2;
  rq.time_limit = -1;
  EXPECT_EQ(message(rq), "time_limit must be a positive number of seconds, got -1");
  rq.time_limit.reset();
  rq.solver = "lkh";
  EXPECT_EQ(message(rq), "unknown solver 'lkh' (available: som-cc, som-nm, genius-fast, genius-quality, som-cc+genius, hgs)");
}
