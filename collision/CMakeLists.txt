rbso_add_library(collision
  SOURCES
    src/collision_world.cpp
  PUBLIC_DEPS rbso_core
  PRIVATE_DEPS rbso::fcl_deps ccd)
