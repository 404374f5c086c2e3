# File readers for real data sets (no simulation or algorithm code).
fleetmap_add_library(io
  SOURCES carmen_log.cpp
  PUBLIC_LINKS fleetmap::geometry
  PRIVATE_LINKS ZLIB::ZLIB)
