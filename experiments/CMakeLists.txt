# `rbso bench`: experiment runner, the runs store (resume, merge), reports and charts, OMPL's log.
rbso_add_library(experiments
  SOURCES
    src/bench_runner.cpp
    src/bench_report.cpp
    src/bench_compare.cpp
    src/bench_stats.cpp
    src/bench_plots.cpp
    src/ompl_log.cpp
  PUBLIC_DEPS rbso_setup
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_include_directories(rbso_experiments PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(rbso_experiments PRIVATE RBSO_VERSION="${PROJECT_VERSION}")
