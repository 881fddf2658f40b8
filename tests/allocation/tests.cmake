# allocation tests: target_sources(rbso_unit_tests PRIVATE ...) with paths relative to tests/
target_sources(rbso_unit_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/allocation/hungarian_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/allocation/augmenting_path_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/allocation/greedy_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/allocation/least_first_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/allocation/lazy_allocation_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/allocation/lazy_missions_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/allocation/cost_models_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/allocation/builtin_allocation_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/allocation/geodesic_cost_model_test.cpp)
# augmenting_path_test.cpp reaches the search's private header.
target_include_directories(rbso_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/allocation/src)
