rbso_add_library(planning
  SOURCES
    src/free_space.cpp
    src/polygon_union.cpp
    src/bug_planner.cpp
    src/bug_run.cpp
    src/bug_bound.cpp
    src/tangent_bug.cpp
    src/geodesic_planner.cpp
    src/nav_mesh.cpp
    src/polyanya.cpp
    src/builtin_planners.cpp
    src/ompl_catalog.cpp
    src/ompl_graph.cpp
    src/ompl_params.cpp
    src/ompl_planner.cpp
  PUBLIC_DEPS rbso_core
  PRIVATE_DEPS Boost::headers rbso::ompl_deps CGAL::CGAL)
