# expect: 3: targets[0]: lies outside the map bounds
bounds: {min: [0, 0], max: [100, 100]}
targets: [[150, 50]]
