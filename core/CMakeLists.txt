# The core: interfaces (planner, strategy, cost model, assigner, allocator, collision checker),
# geometry, world, signal field, parameters, errors, registries, rng, number formatting.
# Header-light: Eigen only in its interface; nothing of YAML, JSON or Boost leaks out.
rbso_add_library(core
  SOURCES
    src/error.cpp
    src/geometry.cpp
    src/world.cpp
    src/signal_field.cpp
    src/rng.cpp
    src/params.cpp
    src/components.cpp
    src/planner.cpp
    src/parallel.cpp
    src/allocator.cpp
    src/format.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS Boost::headers)
# Boost.Geometry's rescale policy trips g++ 12's -Wmaybe-uninitialized inside Boost's own code.
set_source_files_properties(src/geometry.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
