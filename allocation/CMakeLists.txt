rbso_add_library(allocation
  SOURCES
    src/hungarian.cpp
    src/greedy.cpp
    src/cost_models.cpp
    src/builtin_allocation.cpp
  PUBLIC_DEPS rbso_core)
