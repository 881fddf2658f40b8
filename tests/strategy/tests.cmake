# strategy tests: target_sources(rbso_unit_tests PRIVATE ...) with paths relative to tests/
target_sources(rbso_unit_tests PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/strategy/grouping_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/strategy/generation_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/strategy/rbso_strategy_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/strategy/baseline_strategies_test.cpp)
