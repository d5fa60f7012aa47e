// The fleet model (issue 14): fleet files and lists, terminals in the Problem, solutions,
// validator, plan.json version 3 and the fleet lower bound. Solutions here are hand-made or
// brute-forced, so nothing depends on the solvers honouring the fleet.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fleet_brute_force.hpp"
#include "polymtsp/geometry/error.hpp"
#include "polymtsp/plan.hpp"
#include "polymtsp/problem/fleet.hpp"
#include "polymtsp/problem/json_fields.hpp"
#include "polymtsp/problem/plan_json.hpp"
#include "polymtsp/problem/problem.hpp"
#include "polymtsp/problem/solution.hpp"
#include "polymtsp/viz/plan_scene.hpp"

using namespace polymtsp;
using geometry::Point;
using problem::EndKind;
using problem::Fleet;
using problem::Robot;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string fleet_error(const std::string& json) {
  return error_of([&] { problem::fleet_from_json(json, "fleet.json"); });
}

// A 10 x 10 square with the obstacle [4, 6]^2 (map units, scale 1), the depot at (1, 5).
problem::Problem square_problem(const std::vector<Point>& cities, std::optional<Fleet> fleet = std::nullopt) {
  problem::ProblemOptions opt;
  opt.depot = problem::DepotRule::Point;
  opt.depot_point = {1, 5};
  opt.fleet = std::move(fleet);
  return problem::Problem::from_polygon({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{4, 4}, {6, 4}, {6, 6}, {4, 6}}}, cities, opt);
}

const std::vector<Point> kCities = {{1, 1}, {9, 9}, {1, 9}, {9, 2}, {5, 8}};

Robot robot(std::optional<Point> start, EndKind end, Point end_point = {}, double speed = 1) {
  Robot r;
  r.start = start;
  r.end = end;
  r.end_point = end_point;
  r.speed = speed;
  return r;
}

// Random points of the square's free space, at least 0.2 from the obstacle and the border.
std::vector<Point> random_free_points(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(0.2, 9.8);
  std::vector<Point> out;
  while (static_cast<int>(out.size()) < n) {
    const Point p{u(rng), u(rng)};
    if (p.x > 3.8 && p.x < 6.2 && p.y > 3.8 && p.y < 6.2) continue;
    out.push_back(p);
  }
  return out;
}

}  // namespace

TEST(FleetJson, RefusesBadFieldsNamingThem) {
  EXPECT_EQ(fleet_error(R"({"robots": [{}, {}, {"speed": -1}]})"),
            "fleet.json: robots[2].speed must be a positive finite number, got -1");
  EXPECT_EQ(fleet_error(R"({"robots": [{"end": "back"}]})"),
            R"(fleet.json: robots[0].end must be "start", "open" or [x, y], got "back")");
  EXPECT_EQ(fleet_error(R"({"robots": [{"battery": 3}]})"),
            R"(fleet.json: robots[0] has unknown field "battery" (known: name, start, end, max_length, speed))");
  EXPECT_EQ(fleet_error(R"({"robots": [{"name": "a"}, {"name": "a"}]})"),
            R"(fleet.json: robots[1].name "a" is used by an earlier robot)");
  EXPECT_EQ(fleet_error(R"({"robots": []})"), "fleet.json: robots must be a non-empty array of robots, got an empty array");
  EXPECT_EQ(fleet_error(R"({"robots": [{"start": [1]}]})"), "fleet.json: robots[0].start must be [x, y] (2 numbers), got [1]");
  EXPECT_EQ(fleet_error(R"({"robots": [{"max_length": 0}]})"),
            "fleet.json: robots[0].max_length must be a positive number or null (no limit), got 0");
  EXPECT_EQ(fleet_error(R"({"robot": []})"), R"(fleet.json: unknown field "robot" (known: robots))");
  EXPECT_EQ(fleet_error("[1]"), R"(fleet.json: the fleet must be a JSON object {"robots": [...]})");
  // A value nested 10^5 deep: the message described it by dump(), whose recursion overflowed the
  // stack (a hostile-input sweep); such nesting is now refused by the parser. At the limit the
  // message names the value's kind, in one short line.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_EQ(fleet_error(R"({"robots": [{"speed": )" + deep + "}]}"),
            "fleet.json: nests arrays and objects more than 64 levels deep");
  const std::string at_limit = std::string(61, '[') + std::string(61, ']');  // 3 levels above it
  EXPECT_EQ(fleet_error(R"({"robots": [{"speed": )" + at_limit + "}]}"),
            "fleet.json: robots[0].speed must be a positive finite number, got an array of 1");
  EXPECT_EQ(fleet_error(R"({"robots": [{"start": [[[1, 2]]]}]})"),
            "fleet.json: robots[0].start must be [x, y] (2 numbers), got [[[1,2]]]");
}

TEST(JsonDocument, RefusesAKeyTwiceInOneObjectOnly) {
  // The same key in different objects (nested, or array elements) is fine.
  EXPECT_EQ(polymtsp::parse_json_document(R"({"a": {"a": 1}, "b": [{"a": 1}, {"a": 2}]})")["b"][1]["a"], 2);
  auto error = [](const std::string& text) {
    try {
      polymtsp::parse_json_document(text);
    } catch (const polymtsp::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(error(R"({"a": 1, "b": 2, "a": 3})"), R"(key "a" appears twice in one object)");
  EXPECT_EQ(error(R"({"x": [{"k": 1, "k": 1}]})"), R"(key "k" appears twice in one object)");
  EXPECT_EQ(error(R"({"a": 1,})").rfind("not valid JSON ([json.exception.parse_error.101]", 0), 0u);
}

TEST(JsonDescribe, ShowsSmallValuesAndNamesLargeOnes) {
  using nlohmann::json;
  EXPECT_EQ(polymtsp::json_describe(json::parse(R"([1, "x"])")), R"([1,"x"])");
  EXPECT_EQ(polymtsp::json_describe(json(3.5)), "3.5");
  EXPECT_EQ(polymtsp::json_describe(json::parse("[[[[1]]]]")), "[[[[1]]]]");            // 4 levels: shown
  EXPECT_EQ(polymtsp::json_describe(json::parse("[[[[[1]]]]]")), "an array of 1");      // 5: named
  EXPECT_EQ(polymtsp::json_describe(json(std::vector<int>(40, 7))), "an array of 40");  // > 32 values
  EXPECT_EQ(polymtsp::json_describe(json::parse(R"({"a": 1, "b": [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13]})")),
            R"({"a":1,"b":[1,2,3,4,5,6,7,8,9,10,11,12,1...)");  // cut to 40 characters
  EXPECT_EQ(polymtsp::json_describe(json(std::string(500, 'a'))), "a string of 500 bytes");
  // Cut before a character, not inside it: 19 x "é" (2 bytes) after the quote fill 39 bytes.
  std::string accents;
  for (int i = 0; i < 30; ++i) accents += "\xc3\xa9";
  std::string shown = "\"";
  for (int i = 0; i < 19; ++i) shown += "\xc3\xa9";
  EXPECT_EQ(polymtsp::json_describe(json(accents)), shown + "...");
  const json deep = json::parse(std::string(100000, '[') + std::string(100000, ']'));
  EXPECT_EQ(polymtsp::json_describe(deep), "an array of 1");
}

TEST(FleetJson, ReadsEveryField) {
  const Fleet f = problem::fleet_from_json(
      R"({"robots": [{"name": "a", "start": [1, 2], "end": "open", "max_length": 50, "speed": 2},
                     {"end": [3, 4]}, {"end": "start", "max_length": null}]})",
      "fleet.json");
  ASSERT_EQ(f.robots.size(), 3u);
  EXPECT_EQ(f.robots[0].name, "a");
  EXPECT_EQ(f.robots[0].start->x, 1);
  EXPECT_EQ(f.robots[0].start->y, 2);
  EXPECT_EQ(f.robots[0].end, EndKind::Open);
  EXPECT_EQ(f.robots[0].max_length, 50);
  EXPECT_EQ(f.robots[0].speed, 2);
  EXPECT_FALSE(f.robots[1].start.has_value());
  EXPECT_EQ(f.robots[1].end, EndKind::Point);
  EXPECT_EQ(f.robots[1].end_point.y, 4);
  EXPECT_EQ(f.robots[2].end, EndKind::Start);
  EXPECT_TRUE(std::isinf(f.robots[2].max_length));
  EXPECT_EQ(f.robots[1].start_label, "fleet.json: robots[1].start");
}

TEST(FleetLists, BuildsTheFleetAndNamesBadLists) {
  problem::FleetLists l;
  l.prefix = "--";
  l.starts = "1,1; 9,9";
  l.robots = 3;
  l.ends = "open";
  const Fleet f = problem::fleet_from_lists(l);
  ASSERT_EQ(f.robots.size(), 3u);
  EXPECT_EQ(f.robots[1].start->x, 9);
  EXPECT_FALSE(f.robots[2].start.has_value());  // beyond the starts' points: the depot
  for (const Robot& r : f.robots) EXPECT_EQ(r.end, EndKind::Open);
  auto err = [&](problem::FleetLists bad) { return error_of([&] { problem::fleet_from_lists(bad); }); };
  problem::FleetLists bad = l;
  bad.robots = 1;
  EXPECT_EQ(err(bad), "--robots 1 is fewer than the 2 points of --starts");
  bad = l;
  bad.starts = "1,a";
  EXPECT_EQ(err(bad), "--starts point 1: bad number 'a'");
  bad = l;
  bad.starts = "1,1,1";
  EXPECT_EQ(err(bad), "--starts point 1 must be x,y, got '1,1,1'");
  bad = l;
  bad.speeds = "1;2";
  EXPECT_EQ(err(bad), "--speeds must have 3 values (one per robot), got 2");
  bad = l;
  bad.speeds = "1;0;2";
  EXPECT_EQ(err(bad), "--speeds value 2 must be a positive number, got 0");
  bad = l;
  bad.ends = "1,1";
  EXPECT_EQ(err(bad), "--ends must be start, open or 3 points (one per robot), got 1");
  bad = {};
  bad.prefix = "--";
  bad.max_length = 3;
  EXPECT_EQ(err(bad), "--robots is needed: no --starts, --ends points or --speeds say how many robots");
}

TEST(FleetProblem, AppendsDistinctTerminalsAfterTheGoals) {
  Fleet f;
  f.robots = {robot(Point{9, 1}, EndKind::Start), robot(Point{9, 1}, EndKind::Point, {1, 5}),
              robot(std::nullopt, EndKind::Point, {0.5, 9.5}), robot(Point{1, 5}, EndKind::Open)};
  const problem::Problem pr = square_problem(kCities, f);
  const int n = static_cast<int>(kCities.size());
  EXPECT_EQ(pr.goal_count(), n);
  ASSERT_EQ(pr.size(), n + 1 + 2);  // (9, 1) once, (0.5, 9.5); (1, 5) is the depot
  EXPECT_EQ(pr.oracle_points()[n + 1].x, 9);
  EXPECT_EQ(pr.oracle_points()[n + 2].y, 9.5);
  const auto& specs = pr.fleet();
  ASSERT_EQ(specs.size(), 4u);
  EXPECT_EQ(specs[0].start, n + 1);
  EXPECT_TRUE(specs[0].closed());
  EXPECT_EQ(specs[1].start, n + 1);
  EXPECT_EQ(specs[1].end, 0);
  EXPECT_EQ(specs[2].start, 0);
  EXPECT_EQ(specs[2].end, n + 2);
  EXPECT_EQ(specs[3].start, 0);
  EXPECT_TRUE(specs[3].open());
  // Exact oracle distances for the terminals: (9, 1) sees (9, 9) along x = 9.
  EXPECT_NEAR(pr.oracle().city_distance(n + 1, 2), 8.0, 1e-12);
  EXPECT_EQ(pr.input_index(n + 1), -1);
  EXPECT_EQ(error_of([&] { pr.robot_specs(3); }), "robots 3 does not match the fleet's 4 robots");
  EXPECT_EQ(pr.robot_specs(4).size(), 4u);
  // Without a fleet: no terminals, the uniform fleet of any k.
  const problem::Problem plain = square_problem(kCities);
  EXPECT_EQ(plain.size(), n + 1);
  EXPECT_FALSE(plain.has_fleet());
  EXPECT_TRUE(solvers::is_uniform(plain.robot_specs(3)));
}

TEST(FleetProblem, RefusesStartsAndEndsOutsideTheFreeSpace) {
  problem::FleetLists l;
  l.prefix = "--";
  l.starts = "1,1;5,5";
  EXPECT_EQ(error_of([&] { square_problem(kCities, problem::fleet_from_lists(l)); }),
            "--starts point 2 (5, 5) is outside the map or inside an obstacle");
  l.starts = "1,1;11,5";
  EXPECT_EQ(error_of([&] { square_problem(kCities, problem::fleet_from_lists(l)); }),
            "--starts point 2 (11, 5) is outside the map or inside an obstacle");
  l.starts = "1,1;2,2";
  l.ends = "2,2;6.1,5";
  problem::ProblemOptions opt;
  opt.depot = problem::DepotRule::Point;
  opt.depot_point = {1, 5};
  opt.robot_radius = 0.5;
  opt.fleet = problem::fleet_from_lists(l);
  EXPECT_EQ(
      error_of([&] {
        problem::Problem::from_polygon({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, {{{4, 4}, {6, 4}, {6, 6}, {4, 6}}}, kCities, opt);
      }),
      "--ends point 2 (6.1, 5) is within the robot radius 0.5 of an obstacle or the border");
  Fleet f = problem::fleet_from_json(R"({"robots": [{"start": [4.5, 5]}]})", "fleet.json");
  EXPECT_EQ(error_of([&] { square_problem(kCities, f); }),
            "fleet.json: robots[0].start (4.5, 5) is outside the map or inside an obstacle");
}

TEST(FleetProblem, RefusesProvablyImpossibleLimits) {
  // Goal (9, 9) is at least 2 d((1, 5), (9, 9)) > 16 away for a closed robot at the depot.
  Fleet f;
  f.robots = {robot(std::nullopt, EndKind::Start)};
  f.robots[0].max_length = 16;
  EXPECT_EQ(error_of([&] {
              square_problem({{1, 4}, {9, 9}}, f);
            }).rfind("cities[1] at (9, 9) is out of every robot's reach", 0),
            0u);
  // An open robot reaches it within 9 (straight line from the depot passes above the obstacle).
  f.robots.push_back(robot(std::nullopt, EndKind::Open));
  f.robots[1].max_length = 9.5;
  EXPECT_NO_THROW(square_problem({{1, 4}, {9, 9}}, f));
  // A fixed end farther than the limit: even an empty route is too long.
  Fleet g;
  g.robots = {robot(Point{1, 1}, EndKind::Point, {1, 9})};
  g.robots[0].max_length = 7.5;
  EXPECT_EQ(error_of([&] {
              square_problem({{1, 4}}, g);
            }),
            "robot 1: the shortest route from its start to its end is 8, above its max_length 7.5");
}

TEST(FleetValidator, CatchesWrongStartEndTimeAndOverLimit) {
  Fleet f;
  f.robots = {robot(Point{9, 1}, EndKind::Point, {0.5, 9.5}, 2.0), robot(Point{1, 1.5}, EndKind::Open, {}, 0.5),
              robot(std::nullopt, EndKind::Start)};
  const problem::Problem pr = square_problem(kCities, f);
  const std::vector<std::vector<int>> tours = {{4, 2}, {1, 3}, {5}};
  const problem::Solution good = problem::build_solution(pr, tours, pr.fleet());
  ASSERT_TRUE(problem::validate(pr, good, pr.fleet()).ok()) << problem::validate(pr, good, pr.fleet()).detail;
  EXPECT_TRUE(problem::validate(pr, good, 3).ok());
  // Paths: from the start; the open one stops at its last goal.
  EXPECT_EQ(good.tours[0].path.front().x, 9);
  EXPECT_EQ(good.tours[0].path.back().y, 9.5);
  EXPECT_EQ(good.tours[1].path.back().x, kCities[2].x);
  EXPECT_DOUBLE_EQ(good.tours[0].time, good.tours[0].length / 2.0);
  EXPECT_DOUBLE_EQ(good.max_time(), std::max({good.tours[0].time, good.tours[1].time, good.tours[2].time}));

  auto bad = good;
  bad.tours[0].path.front() = {9, 0.5};
  EXPECT_EQ(problem::validate(pr, bad, pr.fleet()).status, problem::ValidationStatus::WrongStart);
  bad = good;
  bad.tours[0].path.pop_back();
  EXPECT_EQ(problem::validate(pr, bad, pr.fleet()).status, problem::ValidationStatus::WrongEnd);
  bad = good;
  bad.tours[1].path.push_back(pr.oracle_points()[0]);  // the open route goes on past its last goal
  EXPECT_EQ(problem::validate(pr, bad, pr.fleet()).status, problem::ValidationStatus::WrongEnd);
  bad = good;
  bad.tours[2].path.front() = {9, 1};
  EXPECT_EQ(problem::validate(pr, bad, pr.fleet()).status, problem::ValidationStatus::PathNotClosed);
  bad = good;
  bad.tours[1].time *= 1.01;
  EXPECT_EQ(problem::validate(pr, bad, pr.fleet()).status, problem::ValidationStatus::TimeMismatch);
  // Hand-made tours swapped between robots: the starts no longer match.
  const problem::Solution swapped = problem::build_solution(pr, {{1, 3}, {4, 2}, {5}}, pr.fleet());
  bad = good;
  bad.tours[0] = swapped.tours[1];
  EXPECT_EQ(problem::validate(pr, bad, pr.fleet()).status, problem::ValidationStatus::WrongStart);

  // The same tours with robot 2 (index 1) limited just below its route: valid but over the limit.
  auto limited = pr.fleet();
  limited[1].max_length = good.tours[1].length * 0.99;
  const auto v = problem::validate(pr, good, limited);
  EXPECT_EQ(v.status, problem::ValidationStatus::OverLengthLimit);
  const std::string msg = problem::over_limit_message(pr, good, limited, "m");
  EXPECT_EQ(msg.rfind("robot 2 route ", 0), 0u) << msg;
  EXPECT_NE(msg.find(" m exceeds its max_length "), std::string::npos) << msg;
  EXPECT_NE(msg.find(" m by "), std::string::npos) << msg;
  EXPECT_EQ(problem::over_limit_message(pr, good, pr.fleet(), "m"), "");
}

TEST(FleetPlanJson, Version3RoundTripsTheFleetFields) {
  Fleet f;
  f.robots = {robot(Point{9, 1}, EndKind::Point, {0.5, 9.5}, 2.0), robot(Point{1, 1.5}, EndKind::Open, {}, 0.5)};
  f.robots[0].name = "alpha";
  f.robots[1].max_length = 1000;
  const problem::Problem pr = square_problem(kCities, f);
  const problem::Solution s = problem::build_solution(pr, {{4, 2}, {1, 3, 5}}, pr.fleet());
  problem::PlanMeta meta;
  meta.solver = "hand";
  meta.robots = 2;
  const nlohmann::json j = problem::plan_to_json(pr, s, meta);
  EXPECT_EQ(j["format_version"], 3);
  EXPECT_EQ(j["tours"][0]["robot"], "alpha");
  EXPECT_EQ(j["tours"][1]["robot"], 1);
  EXPECT_TRUE(j["tours"][1]["end"].is_null());
  EXPECT_TRUE(j["tours"][0]["length_limit"].is_null());
  const problem::PlanFile back = problem::plan_from_json(j.dump(1), "p");
  EXPECT_EQ(back.format_version, 3);
  EXPECT_TRUE(back.feasible);
  EXPECT_DOUBLE_EQ(back.max_time, s.max_time());
  ASSERT_EQ(back.tours.size(), 2u);
  EXPECT_EQ(back.tours[0].robot_name, "alpha");
  EXPECT_EQ(back.tours[0].start.x, 9);
  ASSERT_TRUE(back.tours[0].end.has_value());
  EXPECT_EQ(back.tours[0].end->y, 9.5);
  EXPECT_FALSE(back.tours[1].end.has_value());
  // Pictures name the robots as messages do: by number, and by name when the fleet gives one.
  const viz::Scene sc = viz::plan_scene(pr, s, "t");
  ASSERT_EQ(sc.tour_labels.size(), 2u);
  EXPECT_EQ(sc.tour_labels[0].rfind("robot 1 (alpha): ", 0), 0u) << sc.tour_labels[0];
  EXPECT_EQ(sc.tour_labels[1].rfind("robot 2: ", 0), 0u) << sc.tour_labels[1];
  EXPECT_DOUBLE_EQ(back.tours[0].time, s.tours[0].time);
  EXPECT_EQ(back.tours[0].speed, 2.0);
  EXPECT_EQ(*back.tours[1].length_limit, 1000);
  EXPECT_EQ(back.tours[1].path_goal.back(), 2);  // the open route ends at its last goal
  // Strict reading of the new fields.
  auto with = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json bad = j;
    edit(bad);
    return error_of([&] { problem::plan_from_json(bad.dump(), "p"); });
  };
  EXPECT_EQ(with([](nlohmann::json& b) { b["tours"][0]["start"] = {9, 2}; }), "p: tours[0].path[0] is not at tours[0].start");
  EXPECT_EQ(with([](nlohmann::json& b) { b["tours"][0]["end"] = {9, 2}; }), "p: tours[0].path ends elsewhere than tours[0].end");
  EXPECT_EQ(with([](nlohmann::json& b) { b["tours"][1]["robot"] = 0; }),
            "p: tours[1].robot must be a name or 1 (the tour's index), got 0");
  EXPECT_EQ(with([](nlohmann::json& b) { b.erase("feasible"); }), "p: feasible is missing");
  EXPECT_EQ(with([](nlohmann::json& b) { b["tours"][0]["speed"] = 0; }), "p: tours[0].speed must be a number > 0, got 0");
  EXPECT_EQ(with([](nlohmann::json& b) { b["tours"][0]["time"] = "x"; }), "p: tours[0].time must be a number >= 0, got \"x\"");
  // Over its limit: feasible false.
  Fleet g = f;
  g.robots[1].max_length = s.tours[1].length * 0.999;
  const problem::Problem pg = square_problem(kCities, g);
  const auto over = problem::plan_to_json(pg, problem::build_solution(pg, {{4, 2}, {1, 3, 5}}, pg.fleet()), meta);
  EXPECT_EQ(over["feasible"], false);
}

TEST(FleetRoutes, OpenRouteIsNeverLongerThanTheClosedOneForTheSameOrder) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 10; ++trial) {
    const auto pts = random_free_points(rng, 8);
    const std::vector<Point> cities(pts.begin(), pts.begin() + 7);
    Fleet f;
    f.robots = {robot(pts[7], EndKind::Start), robot(pts[7], EndKind::Open)};
    const problem::Problem pr = square_problem(cities, f);
    std::vector<int> order = {1, 2, 3, 4, 5, 6, 7};
    std::shuffle(order.begin(), order.end(), rng);
    const auto s = problem::build_solution(pr, {order, {}}, pr.fleet());
    const auto o = problem::build_solution(pr, {{}, order}, pr.fleet());
    EXPECT_LE(o.tours[1].length, s.tours[0].length);
    EXPECT_GT(s.tours[0].length, 0);
    EXPECT_EQ(o.tours[0].path.size(), 2u);  // a closed robot without goals stays: [start, start]
    EXPECT_EQ(s.tours[1].path.size(), 1u);  // an open robot without goals: [start]
    EXPECT_TRUE(problem::validate(pr, s, pr.fleet()).ok()) << problem::validate(pr, s, pr.fleet()).detail;
    EXPECT_TRUE(problem::validate(pr, o, pr.fleet()).ok()) << problem::validate(pr, o, pr.fleet()).detail;
  }
}

TEST(FleetPlan, OneClosedRobotAtTheDepotIsTodaysPlan) {
  for (int k : {1, 2}) {
    Fleet f;
    f.robots.assign(static_cast<size_t>(k), Robot{});
    const problem::Problem with = square_problem(kCities, f);
    const problem::Problem without = square_problem(kCities);
    PlanRequest rq;
    rq.robots = k;
    rq.solver = "genius-fast";
    const Plan a = plan(with, rq), b = plan(without, rq);
    ASSERT_TRUE(a.validation.ok()) << a.validation.detail;
    EXPECT_EQ(plan_json_text(with, a, false), plan_json_text(without, b, false));
    rq.robots = 0;  // the fleet's size
    EXPECT_EQ(plan(with, rq).robots, k);
  }
}

TEST(FleetLowerBound, NeverExceedsTheBruteForceOptimum) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> speed(0.5, 2.0);
  int compared = 0;
  for (int trial = 0; trial < 16; ++trial) {
    const int n = 4 + trial % 4;  // 4..7 goals
    const int k = 1 + trial % 3;  // 1..3 robots
    const auto pts = random_free_points(rng, n + 2 * k);
    Fleet f;
    for (int r = 0; r < k; ++r) {
      Robot rb;
      if ((trial + r) % 4 != 0) rb.start = pts[n + 2 * r];  // else the depot
      const int kind = static_cast<int>((trial * 7 + r * 3) % 3);
      rb.end = kind == 0 ? EndKind::Start : kind == 1 ? EndKind::Open : EndKind::Point;
      rb.end_point = pts[n + 2 * r + 1];
      rb.speed = trial % 2 ? speed(rng) : 1.0;
      f.robots.push_back(rb);
    }
    const problem::Problem pr = square_problem(std::vector<Point>(pts.begin(), pts.begin() + n), f);
    const auto opt = polymtsp::testing::brute_force_fleet(pr.oracle(), pr.scale(), pr.goal_count(), pr.fleet());
    ASSERT_TRUE(opt.feasible());
    const double lb = problem::lower_bound(pr, pr.fleet());
    EXPECT_GT(lb, 0);
    EXPECT_LE(lb, opt.max_time * (1 + 1e-12)) << "trial " << trial;
    // The optimum's tours are a valid solution whose objective is the brute force's.
    const auto sol = problem::build_solution(pr, opt.tours, pr.fleet());
    EXPECT_TRUE(problem::validate(pr, sol, pr.fleet()).ok()) << problem::validate(pr, sol, pr.fleet()).detail;
    EXPECT_NEAR(sol.max_time(), opt.max_time, 1e-9 * opt.max_time);
    ++compared;
  }
  EXPECT_EQ(compared, 16);
}

TEST(FleetLowerBound, UniformFleetKeepsThePaperBound) {
  Fleet f;
  f.robots.assign(2, Robot{});
  const problem::Problem pr = square_problem(kCities, f);
  EXPECT_EQ(problem::lower_bound(pr, pr.fleet()), problem::lower_bound(pr, 2));
  // Brute force over the uniform fleet too.
  const auto opt = polymtsp::testing::brute_force_fleet(pr.oracle(), pr.scale(), pr.goal_count(), pr.fleet());
  EXPECT_LE(problem::lower_bound(pr, 2), opt.max_time * (1 + 1e-12));
}
