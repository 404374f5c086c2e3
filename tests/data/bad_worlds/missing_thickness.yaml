name: broken
walls:
  - {from: [0, 0], to: [4, 0], thickness: 0.1}
  - {from: [4, 0], to: [4, 3]}
