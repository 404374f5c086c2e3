fleetmap_add_test(map_union_test
  SOURCES union_map_test.cpp
  LINKS fleetmap::map LABEL unit)
fleetmap_add_test(map_union_kth_test
  SOURCES union_map_kth_test.cpp route_regions.cpp
  LINKS fleetmap::map fleetmap::sim LABEL unit)
fleetmap_add_test(map_landmark_roadmap_test
  SOURCES landmark_roadmap_test.cpp
  LINKS fleetmap::map LABEL unit)
fleetmap_add_test(map_export_test
  SOURCES map_export_test.cpp
  LINKS fleetmap::map_io fleetmap::world nlohmann_json::nlohmann_json LABEL unit)
# Not a test: prints integration timings (README of the report, issue 3 sec. 1).
fleetmap_add_executable(map_union_bench SOURCES union_map_bench.cpp route_regions.cpp
  LINKS fleetmap::map fleetmap::sim)
target_compile_definitions(map_union_bench PRIVATE FLEETMAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
