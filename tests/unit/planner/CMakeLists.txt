# Planner core tests: paths (safe region, admissible paths) and selection (SELECT_NEW_POS),
# written in parallel; each folder is added once it has its own CMakeLists.txt.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/paths/CMakeLists.txt)
  add_subdirectory(paths)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/selection/CMakeLists.txt)
  add_subdirectory(selection)
endif()
