# The installable package as a consumer sees it (issue 12 items 4 and 5): examples/embed against a
# staged `cmake --install` (find_package) and against the source tree (add_subdirectory), and a
# program built from `pkg-config --cflags --libs polymtsp` alone. Each nested build uses this
# build's compiler, launcher (ccache), generator, build type and flags (sanitizers included).
set(stage ${CMAKE_CURRENT_BINARY_DIR}/stage)
set(example ${PROJECT_SOURCE_DIR}/examples/embed)
set(consumer_flags ${CMAKE_CXX_FLAGS} ${POLYMTSP_SANITIZE_COMPILE_FLAGS})
set(consumer_link_flags ${CMAKE_EXE_LINKER_FLAGS} ${POLYMTSP_SANITIZE_LINK_FLAGS})
separate_arguments(consumer_flags)
separate_arguments(consumer_link_flags)
list(JOIN consumer_flags " " consumer_flags_string)
list(JOIN consumer_link_flags " " consumer_link_flags_string)
set(consumer_args -G ${CMAKE_GENERATOR} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
    "-DCMAKE_CXX_FLAGS=${consumer_flags_string}" "-DCMAKE_EXE_LINKER_FLAGS=${consumer_link_flags_string}")
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND consumer_args -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()

# The staged prefix the find_package and pkg-config tests share (a fresh copy each run).
add_test(NAME package_install COMMAND bash -c "rm -rf \"$0\" && \"$1\" --install \"$2\" --prefix \"$0\" > \"$0.log\""
         ${stage} ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR})
set_tests_properties(package_install PROPERTIES FIXTURES_SETUP polymtsp_stage)

add_test(NAME package_find_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.sh
         ${CMAKE_CURRENT_BINARY_DIR}/find_package ${example} 3 ${consumer_args} -DCMAKE_PREFIX_PATH=${stage})
set_tests_properties(package_find_package PROPERTIES FIXTURES_REQUIRED polymtsp_stage
                     ENVIRONMENT EXPECT_CONFIG=${stage}/${CMAKE_INSTALL_LIBDIR}/cmake/polymtsp)

add_test(NAME package_pkg_config COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_pkg_config.sh
         ${stage}/${CMAKE_INSTALL_LIBDIR}/pkgconfig ${CMAKE_CURRENT_SOURCE_DIR}/tiny.cpp ${CMAKE_CURRENT_BINARY_DIR}/pkg_config
         ${CMAKE_CXX_COMPILER_LAUNCHER} ${CMAKE_CXX_COMPILER} ${consumer_flags} ${consumer_link_flags})
set_tests_properties(package_pkg_config PROPERTIES FIXTURES_REQUIRED polymtsp_stage)

# Rebuilds every module inside the consumer's tree (about 2 min without a warm ccache).
add_test(NAME package_add_subdirectory COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.sh
         ${CMAKE_CURRENT_BINARY_DIR}/add_subdirectory ${example} 3 ${consumer_args} -DPOLYMTSP_SOURCE_DIR=${PROJECT_SOURCE_DIR})
set_tests_properties(package_add_subdirectory PROPERTIES LABELS slow TIMEOUT 900)

# The installed Python package imports from the staged prefix (not from the build tree) and plans.
if(POLYMTSP_PYTHON)
  add_test(NAME package_python COMMAND ${Python3_EXECUTABLE} -c
           "import polymtsp, sys; assert polymtsp.__file__.startswith(sys.argv[1]), polymtsp.__file__; pr = polymtsp.Problem.from_points([(0, 0), (1, 0), (0, 1), (1, 1)]); print('installed', polymtsp.plan(pr, robots=2).max_length > 0)"
           ${stage})
  set_tests_properties(package_python PROPERTIES FIXTURES_REQUIRED polymtsp_stage PASS_REGULAR_EXPRESSION "installed True"
                       ENVIRONMENT "PYTHONPATH=${stage}/${POLYMTSP_PYTHON_INSTALL_DIR}")
endif()
