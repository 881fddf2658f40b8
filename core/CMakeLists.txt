rbso_add_library(core
  SOURCES
    src/error.cpp
    src/geometry.cpp
    src/world.cpp
    src/signal_field.cpp
    src/rng.cpp
    src/params.cpp
    src/file_io.cpp
    src/map_io.cpp
    src/grid_map.cpp
    src/grid_formats.cpp
    src/pnm_image.cpp
    src/ros_map.cpp
    src/movingai_map.cpp
    src/scenario.cpp
    src/experiment.cpp
    src/placement.cpp
    src/components.cpp
    src/allocator.cpp
    src/mission.cpp
    src/run_output.cpp
    src/run_render.cpp
    src/map_generator.cpp
    src/svg.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS Boost::headers yaml-cpp nlohmann_json::nlohmann_json)
# Boost.Geometry's rescale policy trips g++ 12's -Wmaybe-uninitialized inside Boost's own code.
set_source_files_properties(src/geometry.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
