# expect: 2: bounds.max: expected a number, got 'ten'
bounds: {min: [0, 0], max: [ten, 100]}
