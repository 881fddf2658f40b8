# libFuzzer targets, one per grid map reader, built from the core and formats sources they need (no OMPL, FCL
# or the rest of rbso): clang with -fsanitize=fuzzer,address,undefined.
#   standalone (what scripts/fuzz.sh does):  cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
#   inside the project:                       cmake -S . -B build -DRBSO_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
cmake_minimum_required(VERSION 3.16)
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(rbso_fuzz LANGUAGES CXX)
  find_package(yaml-cpp REQUIRED)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  find_package(Boost 1.71 REQUIRED)
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "rbso fuzz targets need clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(RBSO_CORE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../core)
set(RBSO_FORMATS_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../formats)
set(RBSO_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)

add_library(rbso_fuzz_core STATIC
  ${RBSO_CORE_DIR}/src/error.cpp
  ${RBSO_CORE_DIR}/src/geometry.cpp
  ${RBSO_CORE_DIR}/src/world.cpp
  ${RBSO_CORE_DIR}/src/format.cpp
  ${RBSO_FORMATS_DIR}/src/file_io.cpp
  ${RBSO_FORMATS_DIR}/src/grid_map.cpp
  ${RBSO_FORMATS_DIR}/src/grid_formats.cpp
  ${RBSO_FORMATS_DIR}/src/pnm_image.cpp
  ${RBSO_FORMATS_DIR}/src/ros_map.cpp
  ${RBSO_FORMATS_DIR}/src/movingai_map.cpp)
target_compile_features(rbso_fuzz_core PUBLIC cxx_std_17)
target_include_directories(rbso_fuzz_core PUBLIC ${RBSO_CORE_DIR}/include ${RBSO_FORMATS_DIR}/include)
target_compile_options(rbso_fuzz_core PUBLIC ${RBSO_FUZZ_FLAGS} PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(rbso_fuzz_core PUBLIC -fsanitize=address,undefined)
target_link_libraries(rbso_fuzz_core PUBLIC Eigen3::Eigen yaml-cpp Boost::headers)

foreach(target fuzz_movingai_map fuzz_movingai_scen fuzz_ros_yaml fuzz_ros_pgm fuzz_ompl_ppm)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE rbso_fuzz_core)
endforeach()
