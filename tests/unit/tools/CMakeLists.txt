# The fleetmap command's own pieces (tools/fleetmap): the supervised child process of `sim`.
if(TARGET fleetmap_sim_report OR TARGET fleetmap::sim_report)
  fleetmap_add_test(child_process_test
    SOURCES child_process_test.cpp
    LINKS fleetmap::sim_report LABEL unit)
  target_include_directories(child_process_test PRIVATE ${PROJECT_SOURCE_DIR})
endif()
