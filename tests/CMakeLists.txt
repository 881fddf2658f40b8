find_package(GTest REQUIRED)
include(GoogleTest)

set(RBSO_TEST_DEFINITIONS
  RBSO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RBSO_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

# Unit tests: one binary (the build is slow enough already).
add_executable(rbso_unit_tests
  core/geometry_test.cpp
  core/map_io_test.cpp
  core/scenario_test.cpp
  core/signal_field_test.cpp
  core/map_generator_test.cpp
  core/svg_test.cpp
  collision/collision_world_test.cpp)
target_link_libraries(rbso_unit_tests PRIVATE rbso::rbso GTest::gtest_main GTest::gmock rbso_warnings)
target_compile_definitions(rbso_unit_tests PRIVATE ${RBSO_TEST_DEFINITIONS})
gtest_discover_tests(rbso_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
