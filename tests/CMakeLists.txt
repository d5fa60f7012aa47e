find_package(GTest REQUIRED)

add_executable(polymtsp_tests
  geometry_test.cpp io_test.cpp mesh_test.cpp paths_test.cpp solvers_test.cpp sensing_test.cpp genius_test.cpp bench_test.cpp
  outputs_test.cpp coords_test.cpp limits_test.cpp clearance_test.cpp solver_contract_test.cpp waypoints_test.cpp
  grid_test.cpp problem_test.cpp viz_test.cpp hgs_test.cpp fleet_model_test.cpp fleet_solver_test.cpp som_polish_test.cpp
  trace_test.cpp)
target_include_directories(polymtsp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(polymtsp_tests PRIVATE
  POLYMTSP_DATA_DIR="${POLYMTSP_DATA_DIR}" POLYMTSP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  POLYMTSP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  # Regression costs (world units) of data/warehouse.txt, k = 3, seed 1, default parameters.
  REGRESSION_WAREHOUSE_CC=63.25945130579886 REGRESSION_WAREHOUSE_NM=69.87889189031597)
target_link_libraries(polymtsp_tests PRIVATE polymtsp_io polymtsp_paths polymtsp_problem polymtsp_solvers polymtsp_plan polymtsp_sensing polymtsp_bench polymtsp_export polymtsp_grid PNG::PNG GTest::gtest GTest::gtest_main polymtsp_warnings)

include(GoogleTest)
gtest_discover_tests(polymtsp_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_test(NAME cli_bad_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_bad_inputs.sh $<TARGET_FILE:polymtsp> ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs)

add_test(NAME cli_fleet COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fleet_cli.sh $<TARGET_FILE:polymtsp> ${PROJECT_SOURCE_DIR})
add_test(NAME cli_outputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_outputs.sh $<TARGET_FILE:polymtsp> ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/three_cities.txt)
add_test(NAME cli_solve_deterministic COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_determinism.sh $<TARGET_FILE:polymtsp> ${PROJECT_SOURCE_DIR}/data/warehouse.txt)
add_test(NAME cli_bench_small_suite COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_bench_small.sh $<TARGET_FILE:polymtsp> ${PROJECT_SOURCE_DIR}/suites/small.json)
add_test(NAME cli_bench_shards COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_bench_shards.sh $<TARGET_FILE:polymtsp>)
add_test(NAME cli_bench_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_bench_inputs.sh $<TARGET_FILE:polymtsp>
         ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs ${PROJECT_SOURCE_DIR}/data)

# Fuzz targets replayed over their regression inputs and the seed corpus (no libFuzzer needed).
foreach(pair map_points:0 simple:1 instance:2 tsplib:3 wkt:4 detect:-1)
  string(REPLACE ":" ";" parts ${pair})
  list(GET parts 0 name)
  list(GET parts 1 id)
  add_executable(replay_${name} ${PROJECT_SOURCE_DIR}/fuzz/fuzz_reader.cpp ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp)
  target_compile_definitions(replay_${name} PRIVATE POLYMTSP_FUZZ_FORMAT=${id})
  target_link_libraries(replay_${name} PRIVATE polymtsp_bench polymtsp_warnings)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_regressions/${name})
  add_test(NAME fuzz_replay_${name} COMMAND replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_regressions/${name}
           ${CMAKE_CURRENT_SOURCE_DIR}/fixtures ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs ${PROJECT_SOURCE_DIR}/data)
endforeach()
add_executable(replay_suite ${PROJECT_SOURCE_DIR}/fuzz/fuzz_suite.cpp ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp)
target_compile_definitions(replay_suite PRIVATE POLYMTSP_FUZZ_BASE="${PROJECT_SOURCE_DIR}/suites")
target_link_libraries(replay_suite PRIVATE polymtsp_bench polymtsp_warnings)
add_test(NAME fuzz_replay_suite COMMAND replay_suite ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_regressions/suite ${PROJECT_SOURCE_DIR}/suites
         ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs)
add_executable(replay_plan ${PROJECT_SOURCE_DIR}/fuzz/fuzz_plan.cpp ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp)
target_link_libraries(replay_plan PRIVATE polymtsp_problem polymtsp_warnings)
add_test(NAME fuzz_replay_plan COMMAND replay_plan ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_regressions/plan ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs)
add_test(NAME cli_sense_components COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_sense_components.sh $<TARGET_FILE:polymtsp> ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/two_rooms.txt)
add_test(NAME cli_distances COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_distances.sh $<TARGET_FILE:polymtsp> ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/square_simple.txt)
# --progress reports both preprocessing stages to the end before the epochs.
add_test(NAME cli_solve_progress COMMAND $<TARGET_FILE:polymtsp> solve ${PROJECT_SOURCE_DIR}/data/warehouse.txt --robots 2 --solver som-cc --progress --quiet)
set_tests_properties(cli_solve_progress PROPERTIES
  PASS_REGULAR_EXPRESSION "preprocessing: reading the map 100 %[^\n]*\npreprocessing: free space and convex cells 100 %[^\n]*\npreprocessing: depot 100 %[^\n]*\npreprocessing: memory estimate 100 %[^\n]*\npreprocessing: visibility graph +0 %.*preprocessing: visibility graph 100 %[^\n]*\npreprocessing: graph index 100 %[^\n]*\npreprocessing: field memory 100 %[^\n]*\npreprocessing: distance fields +[0-9]+ %.*preprocessing: distance fields 100 %[^\n]*\npreprocessing: connectivity and move bounds 100 % [(]1/1, [0-9.]+ s, [0-9.]+ s CPU, peak RSS [0-9]+ MB[)]\nepoch   1")
# --depot center on a Euclidean instance (issue 11 item 7, was a SIGSEGV): the cities' centroid
# becomes an extra depot, so all 4 cities are visited (n=4); from the command line and a suite.
add_test(NAME cli_solve_euclidean_center_depot COMMAND $<TARGET_FILE:polymtsp> solve
         ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/tiny_instance.txt --robots 2 --depot center)
set_tests_properties(cli_solve_euclidean_center_depot PROPERTIES PASS_REGULAR_EXPRESSION "^tiny hgs k=2 n=4 seed=1: L = ")
add_test(NAME cli_bench_euclidean_center_depot COMMAND bash -c
         "rm -rf \"$0\" && \"$1\" bench \"$2\" --out \"$0\" --jobs 1 && grep -c '\"valid\":true' \"$0\"/runs.jsonl"
         ${CMAKE_CURRENT_BINARY_DIR}/euclidean_center_runs $<TARGET_FILE:polymtsp> ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/suite_euclidean_center.json)
set_tests_properties(cli_bench_euclidean_center_depot PROPERTIES PASS_REGULAR_EXPRESSION " 0 invalid[^\n]*\n2\n")
# Issue 11 item 13: --time-limit honoured on a 100 000-city Euclidean instance (generated by the script).
add_test(NAME cli_time_limit_100k COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_time_limit.sh $<TARGET_FILE:polymtsp>)
# Issue 11: a robot radius below 1e-8 of the coordinates is a point robot; GEOS used to drop the hole.
add_test(NAME cli_tiny_radius_keeps_hole COMMAND $<TARGET_FILE:polymtsp> info ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/square_simple.txt --robot-radius 1e-17)
set_tests_properties(cli_tiny_radius_keeps_hole PROPERTIES PASS_REGULAR_EXPRESSION "area +24.000\nvertices +8 [^\n]*\nholes +1\n")
# Issue 12 item 3: problem/ reads no files and draws nothing (it links paths and text only; io/ links
# problem/). grep exits 1 only when it read the folder and found no such include.
add_test(NAME layering_problem_without_io COMMAND bash -c
         "grep -rnE '#include [<\"](polymtsp/(io|viz|bench|sensing)/|cairo)' \"$0\"; test $? -eq 1"
         ${PROJECT_SOURCE_DIR}/src/polymtsp/problem)
# Issue 12: the library refactor (and any later one) leaves plans byte-identical.
add_test(NAME cli_golden_plans COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_golden_plans.sh $<TARGET_FILE:polymtsp> ${PROJECT_SOURCE_DIR})
# Issue 13 items 4 and 5: every plan the test writes (several solvers, maps and an instance, k = 1
# and k = n) validates against schema/plan.schema.json; CSV / nav2 YAML / GeoJSON waypoints parse
# with Python's csv, yaml and json and match the plan's tours; render checks the map's SHA-256.
add_test(NAME cli_plan_format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_plan_format.sh $<TARGET_FILE:polymtsp> ${PROJECT_SOURCE_DIR})
# Issue 13: ROS map_server grids from the command line (import-grid, info, sense + solve).
add_test(NAME cli_grid_import COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_grid_cli.sh $<TARGET_FILE:polymtsp>
         ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs ${POLYMTSP_DATA_DIR})
set_tests_properties(cli_grid_import PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")

# The installable CMake package and pkg-config file, as consumers use them.
add_subdirectory(package)
# Issue 12: `polymtsp solvers --json` lists every solver with each parameter's type, default and
# limits (the default inside its limits or choices).
add_test(NAME cli_solvers_json COMMAND bash -c "\"$0\" solvers --json | python3 -c '
import json, sys
j = json.load(sys.stdin)
names = [s[\"name\"] for s in j]
assert names == [\"som-cc\", \"som-nm\", \"genius-fast\", \"genius-quality\", \"som-cc+genius\", \"hgs\"], names
for s in j:
    assert s[\"description\"] and isinstance(s[\"params\"], list) and s[\"params\"], s[\"name\"]
    for p in s[\"params\"]:
        assert p[\"type\"] in (\"integer\", \"real\", \"choice\"), p
        if p[\"type\"] == \"choice\":
            assert p[\"default\"] in p[\"choices\"], p
        else:
            assert p[\"min\"] <= p[\"default\"] <= p[\"max\"], p
print(len(j), \"solvers ok\")
'" $<TARGET_FILE:polymtsp>)
set_tests_properties(cli_solvers_json PROPERTIES PASS_REGULAR_EXPRESSION "^6 solvers ok")
# solve --labels without a picture is refused (run_bad_inputs.sh always adds --png to solve).
add_test(NAME cli_solve_labels_needs_picture COMMAND bash -c
         "out=$(\"$0\" solve \"$1\" --robots 2 --labels 2>&1); rc=$?; echo \"$out\"; [ $rc = 2 ] && [ \"$out\" = \"polymtsp: error: --labels numbers the goals in the plan's picture: it needs --svg or --png\" ]"
         $<TARGET_FILE:polymtsp> ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/three_cities.txt)

# The Python module (issue 17): pytest over python/tests, importing the package from the build tree.
if(POLYMTSP_PYTHON)
  add_test(NAME python_module COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python_module PROPERTIES TIMEOUT 120 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;POLYMTSP_CLI=$<TARGET_FILE:polymtsp>;POLYMTSP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# The HTML plan viewer in headless Chromium (issue 17); exit 77 (skipped, with its reason) without chromium.
add_test(NAME viewer_browser COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/viewer/browser_test.py $<TARGET_FILE:polymtsp> ${PROJECT_SOURCE_DIR})
set_tests_properties(viewer_browser PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77)
