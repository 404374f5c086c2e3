fleetmap_add_library(world
  SOURCES world.cpp load_world.cpp loader_util.cpp yaml_util.cpp yaml_world_loader.cpp
          sdf_world_loader.cpp pgm_image.cpp raster_contours.cpp map_server_loader.cpp houseexpo_loader.cpp
          reachable_space.cpp
  PUBLIC_LINKS fleetmap::geometry
  PRIVATE_LINKS yaml-cpp tinyxml2::tinyxml2 nlohmann_json::nlohmann_json)
