# SELECT_NEW_POS with the utility T of equation 1 (issue 3, section 3) and the baseline
# strategies of section 5: candidate sampling, step-1 and step-2 scoring, uncertainty model,
# predicted perception. Plain geometry only (no CGAL, no OMPL); polygon_ops for A(q).
set(_fleetmap_selection_dir ${CMAKE_CURRENT_LIST_DIR})
fleetmap_add_library(planner
  SOURCES ${_fleetmap_selection_dir}/utility.cpp
          ${_fleetmap_selection_dir}/uncertainty.cpp
          ${_fleetmap_selection_dir}/selection_index.cpp
          ${_fleetmap_selection_dir}/candidate_sampler.cpp
          ${_fleetmap_selection_dir}/candidate_scoring.cpp
          ${_fleetmap_selection_dir}/visibility_prediction.cpp
          ${_fleetmap_selection_dir}/select_new_pos.cpp
          ${_fleetmap_selection_dir}/strategies.cpp
  PUBLIC_LINKS fleetmap::geometry fleetmap::messages fleetmap::map fleetmap::planner_paths)
