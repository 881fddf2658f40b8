# From a scenario to a running mission: the built-in components registered, each picked by name.
rbso_add_library(setup
  SOURCES
    src/mission_setup.cpp
    src/query_planner.cpp
  PUBLIC_DEPS rbso_engine rbso_reports rbso_collision rbso_planning rbso_allocation rbso_strategy)
