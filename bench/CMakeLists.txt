# benchmarks
# path_planner_bench: visibility graph vs OMPL RRTConnect / PRM* on KTH floors (issue 3, sec. 2).
fleetmap_add_executable(path_planner_bench
  SOURCES path_planner_bench.cpp
  LINKS fleetmap::planner_paths fleetmap::world)
target_compile_definitions(path_planner_bench PRIVATE FLEETMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# journal_bench: the planner's recovery time from its journal (issue 5, section 2).
fleetmap_add_executable(journal_bench
  SOURCES journal_bench.cpp
  LINKS fleetmap::planner_node fleetmap::agent_service CLI11::CLI11 spdlog::spdlog)
target_compile_definitions(journal_bench PRIVATE FLEETMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(journal_bench PRIVATE ${PROJECT_SOURCE_DIR})
# erosion_bench: C_r- by one Clipper offset, tile by tile, and with kept tiles (issue 3, sec. 2).
fleetmap_add_executable(erosion_bench
  SOURCES erosion_bench.cpp
  LINKS fleetmap::geometry fleetmap::world)
target_compile_definitions(erosion_bench PRIVATE FLEETMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
