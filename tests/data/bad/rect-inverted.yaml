# expect: 5: obstacles[1].rect: box is empty or inverted
bounds: {min: [0, 0], max: [100, 100]}
obstacles:
  - rect: {min: [10, 10], max: [20, 20]}
  - rect: {min: [50, 50], max: [40, 60]}
