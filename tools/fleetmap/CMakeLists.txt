fleetmap_add_executable(fleetmap
  SOURCES main.cpp output_files.cpp verb_render.cpp verb_scan.cpp verb_explore.cpp
  LINKS fleetmap::common fleetmap::world fleetmap::perception fleetmap::io fleetmap::viz
        fleetmap::config fleetmap::sim fleetmap::exploration CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog)
target_include_directories(fleetmap PRIVATE ${PROJECT_SOURCE_DIR})
