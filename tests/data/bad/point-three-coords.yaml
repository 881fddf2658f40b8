# expect: 2: bounds.min: expected a point [x, y]
bounds: {min: [0, 0, 0], max: [10, 100]}
