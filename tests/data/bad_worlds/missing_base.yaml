base: does_not_exist.world
starts:
  - [0, 0, 0]
