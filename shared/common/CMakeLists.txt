fleetmap_add_library(common
  SOURCES errors.cpp logging.cpp
  PUBLIC_LINKS spdlog::spdlog)
