# The union map with labelled boundary, free edges, landmarks and the roadmap (paper sections
# 3-5). Pure core: no file I/O. CGAL lives only in union_map.cpp, compiled without -g
# (ARCHITECTURE.md: one CGAL TU costs ~45 s and 1.7 GB at -O2, much more with debug info).
fleetmap_add_library(map
  SOURCES union_map.cpp boundary_clean.cpp free_edges.cpp landmark_map.cpp roadmap.cpp
          map_update.cpp
  PUBLIC_LINKS fleetmap::geometry fleetmap::messages
  PRIVATE_LINKS CGAL::CGAL)
set_source_files_properties(union_map.cpp PROPERTIES COMPILE_OPTIONS "-g0")

# Exports (JSON, GeoJSON, ROS map_server raster) live in the non-core library shared/map_io.
