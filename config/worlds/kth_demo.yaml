# A real KTH floor (kth/50041193.world, see kth/README.md) with landmarks and three start
# poses inside the building, for demos. Starts were drawn with PickStartPoses (radius 0.3 m,
# seed 11, 6 m apart); landmarks stand 2 cm off the nearest wall face, facing the room.
name: kth_demo
base: kth/50041193.world
obstacles:
  - [[-6.15, -33.05], [-5.85, -33.05], [-5.85, -32.75], [-6.15, -32.75]]   # column 4
landmarks:
  - {id: 1, class: poster, pose: [-25.80, 12.90, 0.0], size: 0.6, features: [1.4, 0.75, 0.6]}
  - {id: 2, class: door, pose: [-0.97, -52.93, 1.5708], size: 0.9, features: [2.33, 0.45, 0.25]}
  - {id: 3, class: poster, pose: [-4.07, 34.03, 1.740], size: 0.6, features: [1.45, 0.72, 0.62]}
  - {id: 4, class: column, pose: [-6.0, -32.9, 0.0], size: 0.3, features: [8.3, 0.6, 0.1]}
starts:
  - [-24.11, 16.36, 2.08]
  - [17.16, 7.62, 3.11]
  - [-8.26, -32.90, -1.53]
