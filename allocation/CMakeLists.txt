rbso_add_library(allocation
  SOURCES
    src/hungarian.cpp
    src/greedy.cpp
    src/cost_models.cpp
    src/geodesic_cost_model.cpp
    src/builtin_allocation.cpp
  PUBLIC_DEPS rbso_core rbso_planning)
