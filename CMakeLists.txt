cmake_minimum_required(VERSION 3.16)
project(rbso VERSION 0.1.0 DESCRIPTION "Robotic Brain Storm Optimization with pluggable motion planners"
        LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(rbsoDependencies)

option(RBSO_BUILD_TESTS "Build the test suite" ON)
option(RBSO_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(RBSO_FUZZ "Build the libFuzzer targets of the map readers (clang; see fuzz/CMakeLists.txt)" OFF)
# Sanitizer builds (scripts/sanitizers.sh): every target, and the outside projects the tests build,
# get the flags; the Debian libraries underneath stay uninstrumented.
set(RBSO_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined or thread (empty: none)")
# gcc's -Wmaybe-uninitialized misfires on instrumented code (libstdc++'s <regex> at -O1), so it is
# off there; the Release build keeps it.
if(RBSO_SANITIZE)
  string(APPEND CMAKE_CXX_FLAGS " -fsanitize=${RBSO_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all"
         " -Wno-maybe-uninitialized")
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Warnings for our own code only (never exported). Errors under CI.
add_library(rbso_warnings INTERFACE)
target_compile_options(rbso_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(DEFINED ENV{CI} AND NOT "$ENV{CI}" STREQUAL "" AND NOT "$ENV{CI}" STREQUAL "false")
  target_compile_options(rbso_warnings INTERFACE -Werror)
endif()

# rbso_add_library(<module> SOURCES ... DEPS ...): target rbso_<module>, alias rbso::<module>,
# public headers in <module>/include, installed and exported.
function(rbso_add_library module)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(rbso_${module} ${ARG_SOURCES})
  add_library(rbso::${module} ALIAS rbso_${module})
  set_target_properties(rbso_${module} PROPERTIES EXPORT_NAME ${module} OUTPUT_NAME rbso_${module})
  target_compile_features(rbso_${module} PUBLIC cxx_std_17)
  target_include_directories(rbso_${module} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(rbso_${module} PUBLIC ${ARG_PUBLIC_DEPS}
                        PRIVATE ${ARG_PRIVATE_DEPS} $<BUILD_INTERFACE:rbso_warnings>)
  install(TARGETS rbso_${module} EXPORT rbsoTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# One folder = one module = one target rbso_<module>, each linking only the modules below it
# (cmake/layers.cmake lists the order; the Layering test checks every #include against it).
include(layers)
foreach(module IN LISTS RBSO_MODULES)
  add_subdirectory(${module})
endforeach()

# Umbrella target: everything a user of the library needs, with <rbso/rbso.hpp>.
add_library(rbso_rbso INTERFACE)
add_library(rbso::rbso ALIAS rbso_rbso)
set_target_properties(rbso_rbso PROPERTIES EXPORT_NAME rbso)
target_include_directories(rbso_rbso INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rbso_rbso INTERFACE rbso_experiments)
install(TARGETS rbso_rbso EXPORT rbsoTargets)
install(FILES include/rbso/rbso.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rbso)

add_subdirectory(apps)
option(RBSO_BUILD_PYTHON "Build the Python package (needs pybind11)" ON)
if(RBSO_BUILD_TESTS)
  enable_testing()  # before python/, which adds its pytest suite
endif()
if(RBSO_BUILD_PYTHON)
  add_subdirectory(python)
endif()

include(CMakePackageConfigHelpers)
set(RBSO_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/rbso)
install(EXPORT rbsoTargets NAMESPACE rbso:: DESTINATION ${RBSO_CMAKE_DIR})
configure_package_config_file(cmake/rbsoConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/rbsoConfig.cmake
                              INSTALL_DESTINATION ${RBSO_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/rbsoConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rbsoConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/rbsoConfigVersion.cmake
              cmake/rbsoDependencies.cmake DESTINATION ${RBSO_CMAKE_DIR})

if(RBSO_BUILD_TESTS OR RBSO_BUILD_BENCH)
  add_subdirectory(tests/support)
endif()
if(RBSO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RBSO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(RBSO_FUZZ)
  add_subdirectory(fuzz)
endif()
