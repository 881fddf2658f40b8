# expect: 3: obstacles: expected a list of obstacles
bounds: {min: [0, 0], max: [100, 100]}
obstacles: {rect: {min: [0, 0], max: [1, 1]}}
