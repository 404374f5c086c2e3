# What the programs share (fleetmap, central_planner, robot_agent): output files and how a
# program finds its DDS domain and profiles.
fleetmap_add_library(cli_support
  SOURCES output_files.cpp dds_setup.cpp
  PUBLIC_LINKS fleetmap::common fleetmap::dds nlohmann_json::nlohmann_json)
# Launching, supervising and scoring the multi-process simulation (`fleetmap sim`).
fleetmap_add_library(sim_report
  SOURCES child_process.cpp sim_report.cpp sim_report_read.cpp sim_figure.cpp sim_launch.cpp
          sim_score.cpp fleet_bench_run.cpp
  PUBLIC_LINKS fleetmap::cli_support fleetmap::exploration fleetmap::viz fleetmap::world
               fleetmap::dds fleetmap::bench fleetmap::config spdlog::spdlog)
fleetmap_add_executable(fleetmap
  SOURCES main.cpp verb_render.cpp verb_scan.cpp verb_explore.cpp verb_echo.cpp verb_bench.cpp verb_sim.cpp
  LINKS fleetmap::cli_support fleetmap::sim_report fleetmap::common fleetmap::world fleetmap::perception fleetmap::io fleetmap::viz fleetmap::dds fleetmap::message_json
        fleetmap::config fleetmap::sim fleetmap::exploration fleetmap::bench CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog)
target_include_directories(fleetmap PRIVATE ${PROJECT_SOURCE_DIR})
