# expect: 4: obstacles[0]: expected exactly one of
bounds: {min: [0, 0], max: [100, 100]}
obstacles:
  - {rect: {min: [0, 0], max: [1, 1]}, circle: {center: [5, 5], radius: 1}}
