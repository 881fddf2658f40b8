# expect: 2: bounds.min: number is not finite
bounds: {min: [-.inf, 0], max: [10, 100]}
