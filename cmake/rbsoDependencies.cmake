# The one place that finds rbso's third-party dependencies. Used by the build and by the installed
# rbsoConfig.cmake, so the build and an outside project see the same targets.
#
# Defines (besides the packages' own targets):
#   rbso::ompl_deps  OMPL as one target: ompl::ompl for OMPL >= 1.6, or an interface target built from
#                    OMPL 1.5's OMPL_INCLUDE_DIRS / OMPL_LIBRARIES variables.
#   rbso::fcl_deps   FCL as one target: fcl::fcl (newer FCL) or fcl (0.7).
include_guard(GLOBAL)
include(CMakeFindDependencyMacro)

# find_dependency() returns from the calling file on failure, which is what a package config needs;
# in the build a missing package must stop configuration, so both paths go through this macro.
macro(_rbso_find name)
  if(RBSO_IN_PACKAGE_CONFIG)
    find_dependency(${name} ${ARGN})
  else()
    find_package(${name} REQUIRED ${ARGN})
  endif()
endmacro()

_rbso_find(Eigen3)
_rbso_find(yaml-cpp)
_rbso_find(nlohmann_json)
_rbso_find(ccd)
_rbso_find(fcl)
# OMPL 1.5's config links Boost.Serialization/Filesystem/System by path; without the three -dev
# packages the paths do not exist (the "OMPL/Boost trap"). Find them first for a clear message.
_rbso_find(Boost COMPONENTS serialization filesystem system)
_rbso_find(ompl)
# The geodesic planner's navigation mesh (a constrained Delaunay triangulation; header-only, GMP).
_rbso_find(CGAL)

if(NOT TARGET rbso::fcl_deps)
  add_library(rbso::fcl_deps INTERFACE IMPORTED)
  if(TARGET fcl::fcl)
    set_target_properties(rbso::fcl_deps PROPERTIES INTERFACE_LINK_LIBRARIES fcl::fcl)
  else()
    set_target_properties(rbso::fcl_deps PROPERTIES INTERFACE_LINK_LIBRARIES fcl)
  endif()
endif()

if(NOT TARGET rbso::ompl_deps)
  add_library(rbso::ompl_deps INTERFACE IMPORTED)
  if(TARGET ompl::ompl)
    set_target_properties(rbso::ompl_deps PROPERTIES INTERFACE_LINK_LIBRARIES ompl::ompl)
  else()
    # OMPL 1.5 lists "ode" (a bare library name) among its libraries although nothing of OMPL's
    # geometric planners needs it; keep only what exists as a path or a target.
    set(_rbso_ompl_libs "")
    foreach(_lib IN LISTS OMPL_LIBRARIES)
      if(EXISTS "${_lib}" OR TARGET "${_lib}")
        list(APPEND _rbso_ompl_libs "${_lib}")
      endif()
    endforeach()
    set_target_properties(rbso::ompl_deps PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
      INTERFACE_LINK_LIBRARIES "${_rbso_ompl_libs}")
  endif()
endif()
