# Safe region C_r- and shortest admissible paths (issue 3, section 2): exact visibility graph
# (default) and OMPL RRTConnect / PRM* with an exact motion validator. OMPL only in .cpp files.
#
# OMPL's Debian package (1.5.2) ships omplConfig.cmake with variables, no target, and its
# OMPL_LIBRARIES lists Boost libraries by absolute path plus `ode`, which may be missing;
# OMPL_INCLUDE_DIRS also lists /usr/include, which must not become a -I flag. Keep only the
# OMPL include directory and the libraries that exist (libompl.so pulls the rest itself).
find_package(ompl REQUIRED CONFIG)
if(NOT TARGET fleetmap_ompl)
  add_library(fleetmap_ompl INTERFACE)
  target_include_directories(fleetmap_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIR})
  foreach(_fleetmap_ompl_lib IN LISTS OMPL_LIBRARIES)
    if(IS_ABSOLUTE "${_fleetmap_ompl_lib}")
      if(EXISTS "${_fleetmap_ompl_lib}")
        target_link_libraries(fleetmap_ompl INTERFACE "${_fleetmap_ompl_lib}")
      endif()
    endif()
  endforeach()
endif()

set(_fleetmap_paths_dir ${CMAKE_CURRENT_LIST_DIR})
fleetmap_add_library(planner_paths
  SOURCES ${_fleetmap_paths_dir}/path_planner.cpp
          ${_fleetmap_paths_dir}/safe_region.cpp
          ${_fleetmap_paths_dir}/segment_inside.cpp
          ${_fleetmap_paths_dir}/visibility_graph.cpp
          ${_fleetmap_paths_dir}/visibility_graph_memory.cpp
          ${_fleetmap_paths_dir}/ompl_planner.cpp
  PUBLIC_LINKS fleetmap::geometry
  PRIVATE_LINKS fleetmap_ompl)
