fleetmap_add_test(perception_fit_test
  SOURCES line_fitter_test.cpp local_region_test.cpp radish_scans_test.cpp
  LINKS fleetmap::perception fleetmap::io LABEL unit)
