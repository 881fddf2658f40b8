# A tiny outside project: proves that an installed rbso is found and linked as documented.
cmake_minimum_required(VERSION 3.16)
project(rbso_consumer LANGUAGES CXX)
find_package(rbso REQUIRED)
add_executable(rbso_consumer main.cpp)
target_link_libraries(rbso_consumer PRIVATE rbso::rbso)
