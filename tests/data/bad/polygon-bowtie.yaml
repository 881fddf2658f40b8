# expect: 4: obstacles[0].polygon: not simple
bounds: {min: [0, 0], max: [100, 100]}
obstacles:
  - polygon: [[10, 10], [30, 30], [30, 10], [10, 40]]
