# Central planner core (issue 3): safe region and admissible paths (paths.cmake), and
# SELECT_NEW_POS with the utility T (selection.cmake). The DDS node arrives with issue 4.
include(${CMAKE_CURRENT_SOURCE_DIR}/core/paths.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/core/selection.cmake)
