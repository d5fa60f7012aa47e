cmake_minimum_required(VERSION 3.22)  # Ubuntu 22.04 / ROS 2 Humble ship 3.22
project(polymtsp VERSION 0.1.0 LANGUAGES CXX)

# Embedded with add_subdirectory(), polymtsp builds its libraries only: the parent chooses build
# type and warnings, and our tests, benchmarks, fuzzers and CLI stay off unless asked for.
set(polymtsp_top_level ${PROJECT_IS_TOP_LEVEL})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(polymtsp_top_level)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  get_property(polymtsp_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
  if(NOT CMAKE_BUILD_TYPE AND NOT polymtsp_multi_config)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()

option(POLYMTSP_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(POLYMTSP_BUILD_TESTS "Build the tests" ${polymtsp_top_level})
option(POLYMTSP_BUILD_BENCH "Build the benchmarks" ${polymtsp_top_level})
option(POLYMTSP_BUILD_APPS "Build the polymtsp command line (always built with the tests)" ${polymtsp_top_level})
option(POLYMTSP_FUZZ "Build the libFuzzer targets (clang; implies sanitizers)" OFF)
option(POLYMTSP_WARNINGS "Compile polymtsp's own targets with -Wall -Wextra -Werror" ${polymtsp_top_level})
option(POLYMTSP_INSTALL "Install the libraries, headers, CMake package and pkg-config file" ${polymtsp_top_level})
# GCC's slim LTO objects link only with GCC (a consumer built with clang would miss every symbol),
# hence on for the project's own builds only.
option(POLYMTSP_LTO "Link-time optimisation in Release builds (inlines the geometric predicates across modules)" ${polymtsp_top_level})
# Shared reference data (read-only, optional): next to the checkout, else the project machines'
# fixed location, so a clone elsewhere (CI's fresh clone in /tmp) still runs the shared-data tests.
set(polymtsp_data_default "${PROJECT_SOURCE_DIR}/../shared/data")
if(NOT EXISTS "${polymtsp_data_default}" AND EXISTS "/work/shared/data")
  set(polymtsp_data_default "/work/shared/data")
endif()
set(POLYMTSP_DATA_DIR "${polymtsp_data_default}" CACHE PATH "Shared reference data (read-only, optional)")
if(NOT EXISTS "${POLYMTSP_DATA_DIR}" AND (POLYMTSP_BUILD_TESTS OR POLYMTSP_BUILD_BENCH))
  message(STATUS "Shared data not found at ${POLYMTSP_DATA_DIR}: the tests that need it report SKIPPED")
endif()

if(POLYMTSP_LTO AND CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT POLYMTSP_FUZZ AND NOT POLYMTSP_SANITIZE)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT polymtsp_ipo OUTPUT polymtsp_ipo_msg LANGUAGES CXX)
  if(polymtsp_ipo)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
  else()
    message(STATUS "LTO not supported here: ${polymtsp_ipo_msg}")
  endif()
endif()

include(GNUInstallDirs)
include(${PROJECT_SOURCE_DIR}/cmake/polymtspDependencies.cmake)
# The third-party libraries the installed modules link: one line each. polymtsp_dependency()
# finds the package here and records it for the installed polymtspConfig.cmake (find_dependency)
# and polymtsp.pc (Requires); see cmake/polymtspDependencies.cmake.
polymtsp_dependency(PKG_CONFIG GEOS geos)
polymtsp_dependency(PKG_CONFIG CAIRO cairo cairo-svg cairo-png)
polymtsp_dependency(PACKAGE fmt PC fmt)
polymtsp_dependency(PACKAGE nlohmann_json PC nlohmann_json)
polymtsp_dependency(PACKAGE Threads LIBS -pthread)
polymtsp_dependency(PACKAGE OpenSSL COMPONENTS Crypto PC libcrypto)  # SHA-256 of map files (EVP)
polymtsp_dependency(PACKAGE yaml-cpp PC yaml-cpp)                    # ROS map_server YAML, nav2 waypoint files
polymtsp_dependency(PACKAGE PNG PC libpng)                           # ROS map images
# Only for the command line and the tests (not linked by any installed library).
if(POLYMTSP_BUILD_APPS OR POLYMTSP_BUILD_TESTS)
  find_package(CLI11 REQUIRED)
endif()

# polymtsp_warnings: the flags for polymtsp's own executables (CLI, tests, benchmarks, fuzzers),
# linked PRIVATE by them; never linked by a library, so it stays out of the export set.
# polymtsp_module() gives each library the same warnings as PRIVATE compile options.
set(polymtsp_warning_flags "")
if(POLYMTSP_WARNINGS)
  set(polymtsp_warning_flags -Wall -Wextra -Werror)
endif()
add_library(polymtsp_warnings INTERFACE)
target_compile_options(polymtsp_warnings INTERFACE ${polymtsp_warning_flags})
if(POLYMTSP_FUZZ)
  set(POLYMTSP_SANITIZE ON)
  # Instrument every module for coverage so libFuzzer can steer into the parsers and geometry.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(POLYMTSP_SANITIZE)
  # Directory-wide: every library and executable of this tree is instrumented and linked with the
  # runtime; nothing of it reaches the exported targets.
  set(POLYMTSP_SANITIZE_COMPILE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  set(POLYMTSP_SANITIZE_LINK_FLAGS -fsanitize=address,undefined)
  add_compile_options(${POLYMTSP_SANITIZE_COMPILE_FLAGS})
  add_link_options(${POLYMTSP_SANITIZE_LINK_FLAGS})
  # GCC 12's -Wmaybe-uninitialized reports false positives inside libstdc++ (std::function in
  # std::regex, vector moves in std::optional) once ASan instruments the code; the warning stays
  # visible but does not fail the sanitizer build. Release builds keep it an error.
  if(POLYMTSP_WARNINGS AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND polymtsp_warning_flags -Wno-error=maybe-uninitialized)
    target_compile_options(polymtsp_warnings INTERFACE -Wno-error=maybe-uninitialized)
  endif()
endif()

# One library module: a static library (position-independent: the Python module links them into
# a shared object), exported as polymtsp::<name without the polymtsp_ prefix> (and so aliased
# in-tree). Modules are declared dependencies first: polymtsp_modules lists them in that order
# (polymtsp.pc links them in reverse).
set(polymtsp_modules "")
function(polymtsp_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${M_SOURCES})
  string(REGEX REPLACE "^polymtsp_" "" short ${name})
  add_library(polymtsp::${short} ALIAS ${name})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${short})
  target_compile_features(${name} PUBLIC cxx_std_20)
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${name} PUBLIC ${M_DEPS})
  target_compile_options(${name} PRIVATE ${polymtsp_warning_flags})
  set(polymtsp_modules ${polymtsp_modules} ${name} PARENT_SCOPE)
endfunction()

polymtsp_module(polymtsp_geometry
  SOURCES src/polymtsp/geometry/geos_context.cpp src/polymtsp/geometry/predicates.cpp src/polymtsp/geometry/domain.cpp src/polymtsp/geometry/clearance.cpp
          src/polymtsp/geometry/local_frame.cpp
  DEPS PkgConfig::GEOS fmt::fmt)
polymtsp_module(polymtsp_text
  SOURCES src/polymtsp/text/utf8.cpp src/polymtsp/text/sha256.cpp
  DEPS fmt::fmt OpenSSL::Crypto)
polymtsp_module(polymtsp_mesh
  SOURCES src/polymtsp/mesh/triangulation.cpp src/polymtsp/mesh/convex_partition.cpp src/polymtsp/mesh/cell_locator.cpp src/polymtsp/mesh/segment_walk.cpp
  DEPS polymtsp_geometry)
# ROS map_server occupancy grids -> polygons (issue 13).
polymtsp_module(polymtsp_grid
  SOURCES src/polymtsp/grid/map_yaml.cpp src/polymtsp/grid/image_reader.cpp src/polymtsp/grid/pgm_reader.cpp
          src/polymtsp/grid/png_reader.cpp src/polymtsp/grid/occupancy_grid.cpp src/polymtsp/grid/free_space.cpp
          src/polymtsp/grid/grid_tracer.cpp src/polymtsp/grid/ring_simplifier.cpp src/polymtsp/grid/grid_map.cpp
  DEPS polymtsp_geometry yaml-cpp PNG::PNG)
polymtsp_module(polymtsp_io
  SOURCES src/polymtsp/io/map_reader.cpp src/polymtsp/io/map_writer.cpp src/polymtsp/io/load_problem.cpp
          src/polymtsp/io/output_file.cpp src/polymtsp/io/wkt_writer.cpp src/polymtsp/io/grid_map_file.cpp
  DEPS polymtsp_problem polymtsp_grid)
polymtsp_module(polymtsp_viz
  SOURCES src/polymtsp/viz/render.cpp src/polymtsp/viz/chart.cpp src/polymtsp/viz/grid_image.cpp src/polymtsp/viz/plan_scene.cpp
          src/polymtsp/viz/html_viewer.cpp
  DEPS polymtsp_io PkgConfig::CAIRO)

polymtsp_module(polymtsp_paths
  SOURCES src/polymtsp/paths/oracle.cpp src/polymtsp/paths/visibility.cpp src/polymtsp/paths/geodesic_oracle.cpp
  DEPS polymtsp_mesh Threads::Threads)

polymtsp_module(polymtsp_problem
  SOURCES src/polymtsp/problem/problem.cpp src/polymtsp/problem/problem_input.cpp src/polymtsp/problem/json_fields.cpp
          src/polymtsp/problem/solution.cpp src/polymtsp/problem/plan_json.cpp src/polymtsp/problem/fleet.cpp
          src/polymtsp/solvers/robot_spec.cpp
  DEPS polymtsp_paths polymtsp_text nlohmann_json::nlohmann_json)
# polymtsp/version.hpp: the project version, generated into the build tree (plan.json, --version).
# Installed with the other headers (cmake/polymtspInstall.cmake).
configure_file(${PROJECT_SOURCE_DIR}/src/polymtsp/version.hpp.in ${PROJECT_BINARY_DIR}/generated/polymtsp/version.hpp @ONLY)
target_include_directories(polymtsp_problem PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)

polymtsp_module(polymtsp_export
  SOURCES src/polymtsp/export/waypoints.cpp
  DEPS polymtsp_problem yaml-cpp)

polymtsp_module(polymtsp_solvers
  SOURCES src/polymtsp/solvers/solver.cpp src/polymtsp/solvers/registry.cpp src/polymtsp/solvers/trace.cpp
          src/polymtsp/solvers/som/som.cpp
          src/polymtsp/solvers/som/som_solver.cpp src/polymtsp/solvers/polish/polish.cpp
          src/polymtsp/solvers/genius/geni.cpp src/polymtsp/solvers/genius/genius.cpp
          src/polymtsp/solvers/genius/genius_solver.cpp src/polymtsp/solvers/hybrid/som_genius.cpp
          src/polymtsp/solvers/hgs/instance.cpp src/polymtsp/solvers/hgs/split.cpp src/polymtsp/solvers/hgs/routes.cpp
          src/polymtsp/solvers/hgs/moves/relocate.cpp src/polymtsp/solvers/hgs/moves/swap.cpp
          src/polymtsp/solvers/hgs/moves/two_opt_star.cpp src/polymtsp/solvers/hgs/moves/or_opt.cpp
          src/polymtsp/solvers/hgs/moves/two_opt.cpp src/polymtsp/solvers/hgs/moves/cross_exchange.cpp
          src/polymtsp/solvers/hgs/local_search.cpp
          src/polymtsp/solvers/hgs/individual.cpp src/polymtsp/solvers/hgs/population.cpp
          src/polymtsp/solvers/hgs/crossover.cpp src/polymtsp/solvers/hgs/genetic.cpp src/polymtsp/solvers/hgs/hgs_solver.cpp
          src/polymtsp/solvers/hgs/fallback.cpp
  DEPS polymtsp_problem)

polymtsp_module(polymtsp_plan
  SOURCES src/polymtsp/plan.cpp
  DEPS polymtsp_problem polymtsp_solvers)

polymtsp_module(polymtsp_sensing
  SOURCES src/polymtsp/sensing/sensor_placement.cpp
  DEPS polymtsp_paths)

polymtsp_module(polymtsp_bench
  SOURCES src/polymtsp/bench/suite.cpp src/polymtsp/bench/run_store.cpp src/polymtsp/bench/runner.cpp src/polymtsp/bench/report.cpp
          src/polymtsp/bench/time_to_target.cpp
  DEPS polymtsp_plan polymtsp_sensing polymtsp_viz)
# The run records' version names the commit the binary was built from (generated at every
# build, see the script), in a folder of its own so only polymtsp_bench sees it.
set(POLYMTSP_COMMIT_HEADER ${PROJECT_BINARY_DIR}/generated_bench/polymtsp_build_commit.hpp)
add_custom_target(polymtsp_build_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${POLYMTSP_COMMIT_HEADER} -DVERSION=${PROJECT_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/polymtspBuildCommit.cmake
  BYPRODUCTS ${POLYMTSP_COMMIT_HEADER}
  COMMENT "polymtsp build commit" VERBATIM)
add_dependencies(polymtsp_bench polymtsp_build_commit)
target_include_directories(polymtsp_bench PRIVATE ${PROJECT_BINARY_DIR}/generated_bench)
if(NOT (POLYMTSP_BUILD_APPS OR POLYMTSP_BUILD_TESTS OR POLYMTSP_BUILD_BENCH OR POLYMTSP_FUZZ OR POLYMTSP_INSTALL))
  # Embedded: the experiment layer is built only if the parent links it.
  set_target_properties(polymtsp_bench PROPERTIES EXCLUDE_FROM_ALL ON)
endif()

# The umbrella target consumers link, polymtsp::polymtsp (the executable owns the name polymtsp):
# every module but the experiment layer (polymtsp_bench, installed as polymtsp::bench).
set(polymtsp_umbrella_modules ${polymtsp_modules})
list(REMOVE_ITEM polymtsp_umbrella_modules polymtsp_bench)
add_library(polymtsp_all INTERFACE)
add_library(polymtsp::polymtsp ALIAS polymtsp_all)
set_target_properties(polymtsp_all PROPERTIES EXPORT_NAME polymtsp)
target_link_libraries(polymtsp_all INTERFACE ${polymtsp_umbrella_modules})

if(POLYMTSP_BUILD_APPS OR POLYMTSP_BUILD_TESTS)
  add_executable(polymtsp apps/polymtsp.cpp apps/cli_common.cpp apps/cmd_map.cpp apps/cmd_solve.cpp apps/cmd_sense.cpp apps/cmd_bench.cpp
                 apps/cmd_export.cpp apps/cmd_grid.cpp apps/cmd_view.cpp)
  target_link_libraries(polymtsp PRIVATE polymtsp_bench polymtsp_export CLI11::CLI11 nlohmann_json::nlohmann_json polymtsp_warnings)
endif()

include(${PROJECT_SOURCE_DIR}/cmake/polymtspPython.cmake)  # POLYMTSP_PYTHON: the Python module
if(POLYMTSP_INSTALL)
  include(${PROJECT_SOURCE_DIR}/cmake/polymtspInstall.cmake)
endif()
if(POLYMTSP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(POLYMTSP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(POLYMTSP_FUZZ)
  add_subdirectory(fuzz)
endif()
