fleetmap_add_test(geometry_core_test
  SOURCES pose_test.cpp polygon_test.cpp labelled_polygon_test.cpp
  LINKS fleetmap::geometry LABEL unit)
fleetmap_add_test(geometry_polygon_ops_test
  SOURCES polygon_ops_test.cpp tiled_erosion_test.cpp
  LINKS fleetmap::geometry LABEL unit)
