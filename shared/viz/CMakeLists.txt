fleetmap_add_library(viz
  SOURCES svg.cpp scene.cpp
  PUBLIC_LINKS fleetmap::geometry fleetmap::world fleetmap::perception fleetmap::messages)
