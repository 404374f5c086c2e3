# The only place that parses YAML configuration into options structs.
fleetmap_add_library(config
  SOURCES sensor_config.cpp
  PUBLIC_LINKS fleetmap::perception fleetmap::sim
  PRIVATE_LINKS yaml-cpp)
