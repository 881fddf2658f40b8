rbso_add_library(allocation
  SOURCES
    src/placeholder.cpp
  PUBLIC_DEPS rbso_core rbso_planning)
