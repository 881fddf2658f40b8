# Files: maps (native YAML, ROS map_server, MovingAI, PGM/PNM), scenarios and experiments, the
# map generator, and safe file reading/writing (atomic publication).
rbso_add_library(formats
  SOURCES
    src/file_io.cpp
    src/map_io.cpp
    src/grid_map.cpp
    src/grid_formats.cpp
    src/pnm_image.cpp
    src/ros_map.cpp
    src/movingai_map.cpp
    src/scenario.cpp
    src/experiment.cpp
    src/map_generator.cpp
  PUBLIC_DEPS rbso_core
  PRIVATE_DEPS yaml-cpp)
