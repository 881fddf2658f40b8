# An outside project that plugs its own planner into rbso and runs the paper mission with it.
cmake_minimum_required(VERSION 3.16)
project(rbso_custom_planner LANGUAGES CXX)
find_package(rbso REQUIRED)
add_executable(custom_planner main.cpp)
target_link_libraries(custom_planner PRIVATE rbso::rbso)
