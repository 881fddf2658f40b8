rbso_add_library(allocation
  SOURCES
    src/hungarian.cpp
    src/dynamic_hungarian.cpp
    src/lazy_allocator.cpp
    src/greedy.cpp
    src/cost_models.cpp
    src/geodesic_cost_model.cpp
    src/builtin_allocation.cpp
  PUBLIC_DEPS rbso_core rbso_planning)
