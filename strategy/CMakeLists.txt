rbso_add_library(strategy
  SOURCES
    src/grouping.cpp
    src/generation.cpp
    src/rbso_strategy.cpp
    src/random_walk_strategy.cpp
    src/baseline_strategies.cpp
    src/builtin_strategies.cpp
  PUBLIC_DEPS rbso_core)
