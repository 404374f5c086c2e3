add_subdirectory(fleetmap)
