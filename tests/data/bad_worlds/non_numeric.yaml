bounds: [0, 0, 5, 5]
landmarks:
  - {id: 1, class: poster, pose: [1.0, abc, 0.0]}
