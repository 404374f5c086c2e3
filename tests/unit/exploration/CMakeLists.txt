# The exploration loop (issue 3, section 4) and its metrics: small unit tests, whole runs on
# config/worlds (two rooms, a KTH floor) and the `fleetmap explore` command's exit codes.
fleetmap_add_test(exploration_metrics_test
  SOURCES metrics_test.cpp exploration_map_test.cpp unexplored_edges_test.cpp
  LINKS fleetmap::exploration LABEL unit)
fleetmap_add_test(exploration_localisation_test
  SOURCES localisation_run_test.cpp
  LINKS fleetmap::exploration LABEL unit TIMEOUT 120)
fleetmap_add_test(exploration_run_test
  SOURCES exploration_run_test.cpp
  LINKS fleetmap::exploration LABEL integration TIMEOUT 300)
if(TARGET fleetmap)
  fleetmap_add_test(exploration_cli_test
    SOURCES explore_cli_test.cpp
    LINKS nlohmann_json::nlohmann_json LABEL integration TIMEOUT 300)
  add_dependencies(exploration_cli_test fleetmap)
  target_compile_definitions(exploration_cli_test PRIVATE
    FLEETMAP_BINARY="$<TARGET_FILE:fleetmap>")
endif()
