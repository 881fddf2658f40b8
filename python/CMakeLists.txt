# The Python package `rbso` (README "Python"): the module rbso._rbso (pybind11) and the pure-Python
# package around it. Debian's python3 (/usr/bin/python3) is the interpreter built for: its numpy,
# pandas and pytest are Debian packages, as pybind11 is.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "rbso: Python package not built (needs pybind11-dev and python3-dev; scripts/install-deps.sh)")
  return()
endif()

set(RBSO_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/rbso)
pybind11_add_module(_rbso src/module.cpp)
target_link_libraries(_rbso PRIVATE rbso::rbso rbso_warnings)
target_compile_definitions(_rbso PRIVATE RBSO_VERSION="${PROJECT_VERSION}")
set_target_properties(_rbso PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${RBSO_PYTHON_PACKAGE_DIR})
# The package's Python files next to the module, so that PYTHONPATH=<build>/python imports it.
file(GLOB RBSO_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rbso/*.py)
foreach(source IN LISTS RBSO_PYTHON_SOURCES)
  get_filename_component(name ${source} NAME)
  add_custom_command(TARGET _rbso POST_BUILD
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${RBSO_PYTHON_PACKAGE_DIR}/${name})
endforeach()

# Installed where Debian's python3 looks: <prefix>/lib/python3/dist-packages under /usr, else
# <prefix>/lib/python3.X/dist-packages (/usr/local/lib/python3.11/dist-packages is on its path).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(default_dir lib/python3/dist-packages)
else()
  set(default_dir lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
endif()
set(RBSO_PYTHON_INSTALL_DIR ${default_dir} CACHE STRING "Where the rbso Python package is installed (relative: to the prefix)")
install(TARGETS _rbso LIBRARY DESTINATION ${RBSO_PYTHON_INSTALL_DIR}/rbso COMPONENT python)
install(FILES ${RBSO_PYTHON_SOURCES} DESTINATION ${RBSO_PYTHON_INSTALL_DIR}/rbso COMPONENT python)

if(RBSO_BUILD_TESTS)
  add_test(NAME Python.Pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(Python.Pytest PROPERTIES LABELS integration TIMEOUT 1200
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;RBSO_BINARY=$<TARGET_FILE:rbso>;RBSO_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  add_test(NAME Python.InstalledPackageRunsAMission
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed-work -DPYTHON=${Python3_EXECUTABLE}
                   -DMODULE=$<TARGET_FILE:_rbso> -DSITE=${RBSO_PYTHON_INSTALL_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/installed_package_test.cmake)
  set_tests_properties(Python.InstalledPackageRunsAMission PROPERTIES LABELS integration TIMEOUT 600
                       RESOURCE_LOCK install)
  # The example notebook, executed as a user would (Debian's jupyter-nbconvert and ipykernel).
  find_program(RBSO_JUPYTER jupyter)
  if(RBSO_JUPYTER)
    set(notebook ${PROJECT_SOURCE_DIR}/examples/notebooks/compare_planners.ipynb)
    add_test(NAME Python.ExampleNotebookRuns
             COMMAND ${RBSO_JUPYTER} nbconvert --to notebook --execute --ExecutePreprocessor.timeout=600
                     --output-dir ${CMAKE_CURRENT_BINARY_DIR}/notebooks ${notebook})
    set_tests_properties(Python.ExampleNotebookRuns PROPERTIES LABELS integration TIMEOUT 900
                         ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;RBSO_SOURCE_DIR=${PROJECT_SOURCE_DIR};PYDEVD_DISABLE_FILE_VALIDATION=1")
  else()
    message(STATUS "rbso: the example notebook is not tested (no jupyter; scripts/install-deps.sh installs it)")
  endif()
endif()
