# The benchmark harness (shared/bench, issue 3 section 5): the run list, aggregates, reports
# and charts on hand-made inputs, and `fleetmap bench` end to end on two_rooms.
fleetmap_add_test(bench_test
  SOURCES bench_plan_test.cpp bench_report_test.cpp bench_runner_test.cpp
  LINKS fleetmap::bench LABEL unit)
if(TARGET fleetmap)
  fleetmap_add_test(bench_cli_test
    SOURCES bench_cli_test.cpp
    LINKS tinyxml2::tinyxml2 nlohmann_json::nlohmann_json LABEL integration TIMEOUT 240)
  add_dependencies(bench_cli_test fleetmap central_planner robot_agent)
  target_compile_definitions(bench_cli_test PRIVATE FLEETMAP_BINARY="$<TARGET_FILE:fleetmap>")
endif()
