rbso_add_library(strategy
  SOURCES
    src/placeholder.cpp
  PUBLIC_DEPS rbso_core)
