find_package(GTest REQUIRED)
include(GoogleTest)

set(RBSO_TEST_DEFINITIONS
  RBSO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RBSO_REAL_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps/real")

# Unit tests: one binary (the build is slow enough already).
add_executable(rbso_unit_tests
  core/geometry_test.cpp
  core/planner_contract_test.cpp
  core/parallel_test.cpp
  core/map_io_test.cpp
  core/scenario_test.cpp
  core/signal_field_test.cpp
  core/mission_test.cpp
  core/faults_test.cpp
  core/map_generator_test.cpp
  core/svg_test.cpp
  core/grid_map_test.cpp
  core/grid_formats_test.cpp
  core/real_grid_maps_test.cpp
  core/bad_grid_maps_test.cpp
  apps/real_maps_test.cpp
  collision/collision_world_test.cpp
  experiment/experiment_test.cpp
  experiment/ompl_log_test.cpp
  experiment/bench_plots_test.cpp
  experiment/bench_stats_test.cpp)
# The bench writers are internal to the experiments module (experiments/src).
target_include_directories(rbso_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/experiments/src)
target_link_libraries(rbso_unit_tests PRIVATE rbso::rbso rbso_test_support GTest::gtest_main GTest::gmock nlohmann_json::nlohmann_json
                      rbso_warnings)
target_compile_definitions(rbso_unit_tests PRIVATE ${RBSO_TEST_DEFINITIONS})
foreach(module planning allocation strategy)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${module}/tests.cmake)
endforeach()
gtest_discover_tests(rbso_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Integration tests: the CLI as a user runs it.
add_executable(rbso_integration_tests apps/cli_test.cpp apps/plan_cli_test.cpp apps/trace_test.cpp
  apps/grid_maps_cli_test.cpp apps/bench_cli_test.cpp)
target_link_libraries(rbso_integration_tests PRIVATE rbso::formats GTest::gtest_main nlohmann_json::nlohmann_json rbso_warnings)
target_compile_definitions(rbso_integration_tests PRIVATE ${RBSO_TEST_DEFINITIONS} RBSO_BINARY="$<TARGET_FILE:rbso>")
add_dependencies(rbso_integration_tests rbso)
gtest_discover_tests(rbso_integration_tests PROPERTIES LABELS integration DISCOVERY_TIMEOUT 60)

# The layering check (cmake/layers.cmake): passes on the tree, and fails on a deliberate upward
# include (a core file including the engine).
add_test(NAME Layering.IncludesGoOnlyDown
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.cmake)
add_test(NAME Layering.CatchesAnUpwardInclude
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DEXTRA_FILE=${CMAKE_CURRENT_SOURCE_DIR}/layering/upward_include.hpp:core
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layering.cmake)
set_tests_properties(Layering.IncludesGoOnlyDown Layering.CatchesAnUpwardInclude PROPERTIES LABELS unit)
set_tests_properties(Layering.CatchesAnUpwardInclude PROPERTIES
                     PASS_REGULAR_EXPRESSION "upward_include[.]hpp: module core includes[\r\n ]+rbso/engine/")

# The installed package works from outside projects: install into a temporary prefix, then
# configure, build and run tests/consumer and examples/custom_planner against it.
function(rbso_add_outside_project_test name project exe)
  add_test(NAME ${name}
           COMMAND ${CMAKE_COMMAND}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/${name}-work -DPROJECT=${project} -DEXE=${exe}
                   "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
                   "-DARGS=${ARGN}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
  set_tests_properties(${name} PROPERTIES LABELS integration TIMEOUT 900 RESOURCE_LOCK install)
endfunction()
rbso_add_outside_project_test(InstalledPackage.ConsumerBuildsAndRuns ${CMAKE_CURRENT_SOURCE_DIR}/consumer
                              rbso_consumer ${PROJECT_SOURCE_DIR}/maps/paper-map.yaml ${PROJECT_SOURCE_DIR}/maps/paper.yaml)
rbso_add_outside_project_test(InstalledPackage.CustomPlannerExampleRunsAMission
                              ${PROJECT_SOURCE_DIR}/examples/custom_planner custom_planner
                              ${PROJECT_SOURCE_DIR}/maps/paper.yaml)

# The paper scenario over seeds 1-100 through the CLI, checked from its output files.
add_executable(rbso_paper_tests apps/paper_runs_test.cpp)
target_link_libraries(rbso_paper_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json rbso_warnings)
target_compile_definitions(rbso_paper_tests PRIVATE ${RBSO_TEST_DEFINITIONS} RBSO_BINARY="$<TARGET_FILE:rbso>")
add_dependencies(rbso_paper_tests rbso)
gtest_discover_tests(rbso_paper_tests PROPERTIES LABELS integration TIMEOUT 1200 DISCOVERY_TIMEOUT 60)
