fleetmap_add_test(config_sensor_test
  SOURCES sensor_config_test.cpp
  LINKS fleetmap::config LABEL unit)
