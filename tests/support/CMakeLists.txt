# Reference implementations the tests and benchmarks compare against (not part of the library).
add_library(rbso_test_support STATIC visibility_graph_planner.cpp obstacle_raster.cpp)
target_include_directories(rbso_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rbso_test_support PUBLIC rbso::planning PRIVATE Boost::headers rbso_warnings)
