# expect: 4: obstacles[0].triangle: unknown obstacle kind
bounds: {min: [0, 0], max: [100, 100]}
obstacles:
  - triangle: [[0, 0], [1, 0], [0, 1]]
