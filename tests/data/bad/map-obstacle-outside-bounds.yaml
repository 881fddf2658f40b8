# expect: 5: obstacles[1]: lies wholly outside the map bounds
bounds: {min: [0, 0], max: [10, 10]}
obstacles:
  - {rect: {min: [1, 1], max: [2, 2]}}
  - {rect: {min: [20, 1], max: [22, 2]}}
