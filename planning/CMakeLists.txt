rbso_add_library(planning
  SOURCES
    src/free_space.cpp
    src/bug_planner.cpp
    src/builtin_planners.cpp
  PUBLIC_DEPS rbso_core
  PRIVATE_DEPS Boost::headers)
