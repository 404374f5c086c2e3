# Two 4.8 m x 3.8 m rooms (inner size) joined by a 0.58 m door: narrower than 2 (0.25 + 0.05) m,
# the safe region of the default 0.05 m margin never passes it, the narrow retry's (0.01 m)
# does. For the DDS test of the planner service's retry (tests/system/sim_cli_test.cpp). Made
# for this project (native world format, config/worlds/two_rooms.yaml documents it).
name: narrow_door_058
bounds: [-1.0, -1.0, 11.0, 5.0]
walls:
  - {from: [0.0, 0.0], to: [10.0, 0.0], thickness: 0.2}
  - {from: [10.0, 0.0], to: [10.0, 4.0], thickness: 0.2}
  - {from: [10.0, 4.0], to: [0.0, 4.0], thickness: 0.2}
  - {from: [0.0, 4.0], to: [0.0, 0.0], thickness: 0.2}
  - {from: [5.0, 0.0], to: [5.0, 1.61], thickness: 0.2}   # door between y = 1.71 and 2.29
  - {from: [5.0, 2.39], to: [5.0, 4.0], thickness: 0.2}
starts:
  - [1.5, 2.0, 0.0]
