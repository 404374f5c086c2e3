# Pure perception core: no file I/O, no YAML, no DDS.
fleetmap_add_library(perception
  SOURCES line_fitter.cpp local_region.cpp scan_matcher.cpp landmark_classifier.cpp
  PUBLIC_LINKS fleetmap::geometry fleetmap::messages)
