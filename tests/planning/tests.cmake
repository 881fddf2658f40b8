# planning tests: target_sources(rbso_unit_tests PRIVATE ...) with paths relative to tests/
target_sources(rbso_unit_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/planning/free_space_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planning/polygon_union_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planning/bug_planner_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planning/bug_bound_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planning/ompl_planner_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planning/geodesic_planner_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planning/geodesic_reference_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planning/nav_mesh_chain_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planning/cancel_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planning/radius_zero_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/planning/obstacle_raster_test.cpp)
# Private headers of planning/ (the static rbso_planning) that the tests use.
target_include_directories(rbso_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/planning/src)
