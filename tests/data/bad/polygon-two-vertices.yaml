# expect: 4: obstacles[0].polygon: at least 3 distinct vertices
bounds: {min: [0, 0], max: [100, 100]}
obstacles:
  - polygon: [[10, 10], [20, 20]]
