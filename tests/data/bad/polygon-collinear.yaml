# expect: 4: obstacles[0].polygon: degenerate
bounds: {min: [0, 0], max: [100, 100]}
obstacles:
  - polygon: [[10, 10], [20, 20], [30, 30]]
