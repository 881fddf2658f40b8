# The mission engine: placement of robots and targets, the iteration loop, motion, sensing, capture.
rbso_add_library(engine
  SOURCES
    src/placement.cpp
    src/mission.cpp
  PUBLIC_DEPS rbso_core rbso_formats)
