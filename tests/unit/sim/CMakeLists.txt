fleetmap_add_test(sim_sensors_test
  SOURCES test_worlds.cpp laser_simulator_test.cpp odometry_simulator_test.cpp
          camera_simulator_test.cpp laser_kth_test.cpp
  LINKS fleetmap::sim LABEL unit)
# The landmark classifier is perception code; its test lives here so that the perception
# test folder stays with its own engineer.
fleetmap_add_test(perception_landmark_classifier_test
  SOURCES landmark_classifier_test.cpp
  LINKS fleetmap::perception LABEL unit)
