# Simulated sensors against a ground-truth world (laser, odometry, camera).
fleetmap_add_library(sim
  SOURCES segment_grid.cpp laser_simulator.cpp odometry_simulator.cpp camera_simulator.cpp
  PUBLIC_LINKS fleetmap::world fleetmap::perception)
