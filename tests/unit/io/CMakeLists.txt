fleetmap_add_test(io_carmen_test
  SOURCES carmen_log_test.cpp
  LINKS fleetmap::io LABEL unit)
