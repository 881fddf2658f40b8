rbso_add_library(planning
  SOURCES
    src/placeholder.cpp
  PUBLIC_DEPS rbso_core
  PRIVATE_DEPS Boost::headers)
