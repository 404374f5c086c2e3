fleetmap_add_test(world_loader_test
  SOURCES sdf_loader_test.cpp map_loader_test.cpp yaml_loader_test.cpp bad_worlds_test.cpp
  LINKS fleetmap::world LABEL unit)
fleetmap_add_test(world_reachable_space_test
  SOURCES reachable_space_test.cpp
  LINKS fleetmap::world LABEL unit)
