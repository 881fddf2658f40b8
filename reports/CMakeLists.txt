# What a run leaves behind: results.json, trajectory.csv, captures, and the SVG writer that draws
# run pictures and bench charts.
rbso_add_library(reports
  SOURCES
    src/svg.cpp
    src/run_output.cpp
    src/run_render.cpp
    src/json.cpp
  PUBLIC_DEPS rbso_engine nlohmann_json::nlohmann_json)
