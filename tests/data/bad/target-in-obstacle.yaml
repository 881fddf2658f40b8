# expect: 6: targets[1]: lies inside obstacle 0
bounds: {min: [0, 0], max: [100, 100]}
obstacles:
  - rect: {min: [10, 10], max: [20, 20]}
targets: [[50, 50],
  [15, 15]]
