# The robot agent's core: the per-scan perception pipeline (paper 3.1-3.3). The DDS node and
# the robot_agent binary arrive with issue 4.
fleetmap_add_library(agent_core
  SOURCES core/perception_pipeline.cpp core/local_point_model.cpp
  PUBLIC_LINKS fleetmap::perception fleetmap::messages)
