rbso_add_library(core
  SOURCES
    src/error.cpp
    src/geometry.cpp
    src/world.cpp
    src/signal_field.cpp
    src/rng.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS Boost::headers yaml-cpp nlohmann_json::nlohmann_json)
