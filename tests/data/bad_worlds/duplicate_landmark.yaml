bounds: [0, 0, 5, 5]
landmarks:
  - {id: 7, class: poster, pose: [1, 1, 0]}
  - {id: 7, class: door, pose: [2, 2, 0]}
