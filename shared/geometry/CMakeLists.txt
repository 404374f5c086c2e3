fleetmap_add_library(geometry
  SOURCES pose.cpp segment.cpp polygon.cpp labelled_polygon.cpp
  PUBLIC_LINKS fleetmap::common Eigen3::Eigen)
