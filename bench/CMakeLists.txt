# benchmarks
# path_planner_bench: visibility graph vs OMPL RRTConnect / PRM* on KTH floors (issue 3, sec. 2).
fleetmap_add_executable(path_planner_bench
  SOURCES path_planner_bench.cpp
  LINKS fleetmap::planner_paths fleetmap::world)
target_compile_definitions(path_planner_bench PRIVATE FLEETMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
