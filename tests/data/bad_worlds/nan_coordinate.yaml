obstacles:
  - [[0, 0], [.nan, 0], [1, 1]]
