fleetmap_add_library(world
  SOURCES world.cpp
  PUBLIC_LINKS fleetmap::geometry)
