# Exports of the map (not a core layer: it may use nlohmann-json; still no file I/O, the
# callers write the strings).
fleetmap_add_library(map_io
  SOURCES map_export.cpp ros_map.cpp
  PUBLIC_LINKS fleetmap::map
  PRIVATE_LINKS nlohmann_json::nlohmann_json)
