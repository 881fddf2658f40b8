find_package(benchmark REQUIRED)
add_executable(rbso_bench collision_bench.cpp hungarian_bench.cpp planning_bench.cpp geodesic_bench.cpp ompl_bench.cpp)
target_link_libraries(rbso_bench PRIVATE rbso::rbso rbso_test_support benchmark::benchmark_main rbso_warnings)
target_compile_definitions(rbso_bench PRIVATE RBSO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
