# Two 4.8 m x 3.8 m rooms (inner size) joined by a 0.64 m door, for the test of the YAML keys
# robot.safety_margin_m and robot.narrow_margin_m (tests/unit/exploration/explore_cli_test.cpp).
# Made for this project (native world format, config/worlds/two_rooms.yaml documents it). With
# exact localisation the robot, seeing the door once from 3.5 m, maps it narrower than 0.64 m:
# C_r- passes it with a 0.02 m margin, or with the narrow retry, and not with 0.05 m alone
# (docs/benchmark.md, problem 7).
name: narrow_door_064
bounds: [-1.0, -1.0, 11.0, 5.0]
walls:
  - {from: [0.0, 0.0], to: [10.0, 0.0], thickness: 0.2}
  - {from: [10.0, 0.0], to: [10.0, 4.0], thickness: 0.2}
  - {from: [10.0, 4.0], to: [0.0, 4.0], thickness: 0.2}
  - {from: [0.0, 4.0], to: [0.0, 0.0], thickness: 0.2}
  - {from: [5.0, 0.0], to: [5.0, 1.58], thickness: 0.2}   # door between y = 1.68 and 2.32
  - {from: [5.0, 2.42], to: [5.0, 4.0], thickness: 0.2}
starts:
  - [1.5, 2.0, 0.0]
