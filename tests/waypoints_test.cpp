// Plan format version 2 (goals, path_goal, map SHA-256) and the waypoints built from it
// (issue 13 items 4 and 5). The files themselves are read with Python's parsers in
// run_plan_format.sh; here: the library's rules on small hand-made plans.
#include "polymtsp/export/waypoints.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "polymtsp/geometry/error.hpp"
#include "polymtsp/io/load_problem.hpp"
#include "polymtsp/io/map_file.hpp"
#include "polymtsp/problem/plan_json.hpp"
#include "polymtsp/problem/problem.hpp"
#include "polymtsp/problem/solution.hpp"
#include "polymtsp/text/sha256.hpp"
#include "support/data_path.hpp"

using namespace polymtsp;
using geometry::Point;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A version-2 plan of one tour over `path` with goals at the flagged points.
problem::PlanFile one_tour(std::vector<Point> path, std::vector<int> path_goal, double scale = 1) {
  problem::PlanFile plan;
  plan.format_version = 2;
  plan.robots = 1;
  plan.scale = scale;
  plan.depot = path.front();
  problem::PlanTour t;
  t.path = std::move(path);
  t.path_goal = std::move(path_goal);
  for (size_t i = 0; i < t.path.size(); ++i)
    if (t.path_goal[i] >= 0) {
      t.goals.push_back(t.path[i]);
      t.cities.push_back(static_cast<int>(10 + i));  // input positions, distinct from path indices
    }
  plan.tours.push_back(t);
  return plan;
}

}  // namespace

TEST(Sha256, MatchesTheFips180TestVectors) {
  EXPECT_EQ(text::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(text::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_TRUE(text::is_sha256_hex(text::sha256_hex("x")));
  EXPECT_FALSE(text::is_sha256_hex(std::string(64, 'A')));  // upper case is not what we write
  EXPECT_FALSE(text::is_sha256_hex(std::string(63, '0')));
}

TEST(PlanJson, WorldUnitComesFromTheMap) {
  const std::string text =
      "[INFO]\nUNITS=m\n[MAP_POINTS]\n1 0 0\n2 4 0\n3 4 4\n4 0 4\n[MAP_BORDER]\n1\n2\n3\n4\n[CITY_POINTS]\n1 1 1\n2 3 3\n";
  const problem::Problem pr = io::problem_from_file(io::parse_map_text(text, "units.txt"), {});
  EXPECT_EQ(pr.input().world_unit, "m");
  problem::PlanMeta meta;
  meta.solver = "som-cc";
  meta.robots = 1;
  EXPECT_EQ(problem::plan_to_json(pr, problem::build_solution(pr, {{1, 2}}), meta)["world_unit"], "m");
}

TEST(PlanJson, Version2RecordsTheMapGoalsAndWhichPathPointsAreGoals) {
  const std::string map = polymtsp::testing::fixture("fixtures/square_simple.txt");
  problem::ProblemOptions opt;
  opt.robot_radius = 0.25;
  const problem::Problem pr = io::load_problem(map, opt);
  const problem::Solution s = problem::build_solution(pr, {{1, 2}, {3}});
  problem::PlanMeta meta;
  meta.solver = "som-cc";
  meta.robots = 2;
  const nlohmann::json j = problem::plan_to_json(pr, s, meta);
  EXPECT_EQ(j["format"], "polymtsp-plan");
  EXPECT_EQ(j["format_version"], problem::kPlanFormatVersionPlain);
  EXPECT_EQ(j["map_file"], "square_simple.txt");
  EXPECT_EQ(j["map_sha256"], text::sha256_hex(slurp(map)));
  EXPECT_EQ(j["robot_radius"], 0.25);
  EXPECT_EQ(j["world_unit"], "unit");  // the map names no unit
  const problem::PlanFile back = problem::plan_from_json(j.dump(), "plan.json");
  EXPECT_EQ(back.format_version, 2);
  EXPECT_EQ(back.scale, 0.5);
  EXPECT_EQ(back.map_sha256, text::sha256_hex(slurp(map)));
  for (size_t t = 0; t < 2; ++t) {
    const problem::PlanTour& tour = back.tours[t];
    ASSERT_EQ(tour.goals.size(), s.tours[t].cities.size());
    for (size_t g = 0; g < tour.goals.size(); ++g) {
      const Point c = pr.input_cities()[tour.cities[g]] + pr.origin();  // the input city itself
      EXPECT_EQ(tour.goals[g].x, c.x);
      EXPECT_EQ(tour.goals[g].y, c.y);
    }
    ASSERT_EQ(tour.path_goal.size(), tour.path.size());
    int next = 0;
    for (size_t i = 0; i < tour.path.size(); ++i)
      if (tour.path_goal[i] >= 0) {
        EXPECT_EQ(tour.path_goal[i], next++);
        EXPECT_TRUE(geometry::same_coordinates(tour.path[i], tour.goals[tour.path_goal[i]]));
      }
    EXPECT_EQ(next, static_cast<int>(tour.goals.size()));
  }
}

TEST(PlanJson, Version1PlansStillReadAndAreAcceptedOverAnyMap) {
  const std::string v1 = slurp(polymtsp::testing::fixture("bad_inputs/plan_v1_three_cities.json"));
  const problem::PlanFile plan = problem::plan_from_json(v1, "v1.json");
  EXPECT_EQ(plan.format_version, 1);
  EXPECT_FALSE(plan.map_sha256);
  EXPECT_TRUE(plan.tours[0].goals.empty());
  EXPECT_FALSE(problem::plan_map_mismatch(plan, text::sha256_hex("any map")));
  EXPECT_THROW(exporter::plan_waypoints(plan), InputError);  // no goal flags to export
}

TEST(PlanJson, MapMismatchNamesTheRecordedMap) {
  problem::PlanFile plan = one_tour({{0, 0}, {1, 0}, {0, 0}}, {-1, 0, -1});
  plan.map_file = "hall.yaml";
  plan.map_sha256 = text::sha256_hex("hall");
  EXPECT_FALSE(problem::plan_map_mismatch(plan, text::sha256_hex("hall")));
  const auto why = problem::plan_map_mismatch(plan, text::sha256_hex("other"));
  ASSERT_TRUE(why);
  EXPECT_EQ(*why, "made for hall.yaml (SHA-256 " + text::sha256_hex("hall").substr(0, 12) + "...)");
}

TEST(PlanJson, Version2GoalFlagsMustBeConsistent) {
  const std::string head =
      R"({"format":"polymtsp-plan","format_version":2,"polymtsp_version":"0.1.0","map_file":null,"map_sha256":null,)"
      R"("robot_radius":0,"world_unit":"unit","scale":1,"solver":"x","robots":1,"max_length":4,"depot":[0,0],"tours":[)";
  auto plan = [&](const std::string& tour) { return head + tour + "]}"; };
  const std::string good = R"({"cities":[5],"length":4,"path":[[0,0],[2,0],[0,0]],"goals":[[2,0]],"path_goal":[-1,0,-1]})";
  EXPECT_NO_THROW(problem::plan_from_json(plan(good), "p"));
  auto message = [&](const std::string& tour) {
    try {
      problem::plan_from_json(plan(tour), "p");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(R"({"cities":[5],"length":4,"path":[[0,0],[2,0],[0,0]],"goals":[[2,0]],"path_goal":[-1,-1,-1]})"),
            "p: tours[0].path_goal flags 0 of the 1 goals");
  EXPECT_EQ(message(R"({"cities":[5],"length":4,"path":[[0,0],[2,0],[0,0]],"goals":[[2,0]],"path_goal":[0,-1,-1]})"),
            "p: tours[0].path_goal[0] must be -1 (the first and last path points are the depot), got 0");
  EXPECT_EQ(message(R"({"cities":[5],"length":4,"path":[[0,0],[2,0],[0,0]],"goals":[[2,1]],"path_goal":[-1,0,-1]})"),
            "p: tours[0].path_goal[1] flags goal 0, but tours[0].path[1] is not at tours[0].goals[0]");
  EXPECT_EQ(message(R"({"cities":[5],"length":4,"path":[[0,0],[2,0],[0,0]],"goals":[],"path_goal":[-1,0,-1]})"),
            "p: tours[0].goals must be an array of 1 points (one per city), got []");
  EXPECT_EQ(message(R"({"cities":[5],"length":4,"path":[[0,0],[2,0],[0,0]],"goals":[[2,0]],"path_goal":[-1,0]})"),
            "p: tours[0].path_goal must be an array of 3 integers (one per path point), got [-1,0]");
  EXPECT_EQ(message(R"({"cities":[5],"length":4,"path":[[0,0],[2,0],[0,0]],"goals":[[2,0]],"path_goal":[-1,1,-1]})"),
            "p: tours[0].path_goal[1] must be an integer in [-1, 0], got 1");
}

TEST(Waypoints, KindsLengthsAndHeadingsFollowThePath) {
  // start (0,0) -> via (3,0) -> goal (3,4), the same point again (a zero-length step: its heading
  // looks past it) -> goal (0,4) -> end (0,0). Scale 2.
  const problem::PlanFile plan = one_tour({{0, 0}, {3, 0}, {3, 4}, {3, 4}, {0, 4}, {0, 0}}, {-1, -1, 0, -1, 1, -1}, 2);
  const auto w = exporter::plan_waypoints(plan);
  ASSERT_EQ(w.size(), 1u);
  ASSERT_EQ(w[0].size(), 6u);
  const std::vector<exporter::WaypointKind> kinds = {exporter::WaypointKind::Start, exporter::WaypointKind::Via,
                                                     exporter::WaypointKind::Goal,  exporter::WaypointKind::Via,
                                                     exporter::WaypointKind::Goal,  exporter::WaypointKind::End};
  const double pi = std::numbers::pi;
  const std::vector<double> yaw = {0, pi / 2, pi, pi, -pi / 2, -pi / 2};  // the last keeps its arrival heading
  const std::vector<double> length = {0, 6, 14, 14, 20, 28};              // world units = map units x 2
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(w[0][i].kind, kinds[i]) << i;
    EXPECT_NEAR(w[0][i].yaw, yaw[i], 1e-15) << i;
    EXPECT_DOUBLE_EQ(w[0][i].length, length[i]) << i;
  }
  EXPECT_EQ(w[0][2].order, 0);
  EXPECT_EQ(w[0][2].city, 12);
  EXPECT_EQ(w[0][4].order, 1);
  EXPECT_EQ(w[0][4].city, 14);
  EXPECT_EQ(w[0][1].order, -1);
  EXPECT_EQ(w[0][1].city, -1);
}

TEST(Waypoints, APathThatNeverMovesFacesZero) {
  const auto w = exporter::plan_waypoints(one_tour({{1, 1}, {1, 1}}, {-1, -1}));
  EXPECT_EQ(w[0][0].yaw, 0);
  EXPECT_EQ(w[0][1].yaw, 0);
  EXPECT_EQ(w[0][1].kind, exporter::WaypointKind::End);
}

TEST(Waypoints, FormatComesFromTheExtension) {
  using exporter::WaypointFormat;
  EXPECT_EQ(exporter::waypoint_format_of("a/b.csv"), WaypointFormat::Csv);
  EXPECT_EQ(exporter::waypoint_format_of("route.YAML"), WaypointFormat::Nav2Yaml);
  EXPECT_EQ(exporter::waypoint_format_of("route.yml"), WaypointFormat::Nav2Yaml);
  EXPECT_EQ(exporter::waypoint_format_of("r.GeoJSON"), WaypointFormat::GeoJson);
  EXPECT_FALSE(exporter::waypoint_format_of("r.json"));
  EXPECT_FALSE(exporter::waypoint_format_of("csv"));
  EXPECT_FALSE(exporter::waypoint_format_of("-"));
}

TEST(Waypoints, YamlNumbersAreFloatsEvenWhenWhole) {
  // 1e+20 and 3 must reach a YAML 1.1 reader as floats ("1.0e+20", "3.0"), not a string or an int.
  const auto text =
      exporter::waypoints_text(one_tour({{3, 1e20}, {4, 1e20}, {3, 1e20}}, {-1, 0, -1}), exporter::WaypointFormat::Nav2Yaml);
  EXPECT_NE(text.find("{x: 3.0, y: 1.0e+20, z: 0.0}"), std::string::npos) << text;
}

TEST(PlanJson, APlanOfParsedTextNamesNoMapFile) {
  const std::string text = "[BORDER]\n0 0\n10 0\n10 10\n0 10\n[CITIES]\n1 1\n9 9\n";
  const problem::Problem pr = io::problem_from_file(io::parse_map_text(text, "in memory"), {});
  problem::PlanMeta meta;
  meta.robots = 1;
  const nlohmann::json j = problem::plan_to_json(pr, problem::build_solution(pr, {{1, 2}}), meta);
  EXPECT_TRUE(j["map_file"].is_null());
  EXPECT_TRUE(j["map_sha256"].is_null());
  EXPECT_FALSE(problem::plan_from_json(j, "p").map_sha256);
}
