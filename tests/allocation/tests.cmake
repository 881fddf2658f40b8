# allocation tests: target_sources(rbso_unit_tests PRIVATE ...) with paths relative to tests/
target_sources(rbso_unit_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/allocation/hungarian_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/allocation/greedy_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/allocation/lazy_allocation_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/allocation/lazy_missions_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/allocation/cost_models_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/allocation/builtin_allocation_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/allocation/geodesic_cost_model_test.cpp)
