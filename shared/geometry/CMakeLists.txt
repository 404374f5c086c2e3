fleetmap_add_library(geometry
  SOURCES pose.cpp segment.cpp polygon.cpp labelled_polygon.cpp polygon_ops.cpp tiled_erosion.cpp
  PUBLIC_LINKS fleetmap::common Eigen3::Eigen
  PRIVATE_LINKS PkgConfig::POLYCLIPPING)
