bounds: [0, 0, 5, 5]
starts:
  - [1, 2]
