fleetmap_add_test(planner_paths_test
  SOURCES safe_region_test.cpp segment_inside_test.cpp visibility_graph_test.cpp
  LINKS fleetmap::planner_paths LABEL unit)
fleetmap_add_test(planner_paths_world_test
  SOURCES ompl_planner_test.cpp kth_floor_test.cpp visibility_graph_memory_test.cpp
  LINKS fleetmap::planner_paths fleetmap::world LABEL unit)
