# expect: 4: obstacles[0].polygon: expected a list of points
bounds: {min: [0, 0], max: [100, 100]}
obstacles:
  - polygon: {a: 1}
