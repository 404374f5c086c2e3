# SELECT_NEW_POS, the utility T and the baseline strategies (issue 3, sections 3 and 5), on
# hand-built scenes with a straight-line fake path planner.
fleetmap_add_test(planner_selection_test
  SOURCES utility_test.cpp uncertainty_test.cpp candidate_sampler_test.cpp
          visibility_prediction_test.cpp select_new_pos_test.cpp strategies_test.cpp
          free_edge_index_test.cpp step1_ranking_test.cpp selection_index_test.cpp
  LINKS fleetmap::planner LABEL unit)
