# expect: 2: bounds.max: number is not finite
bounds: {min: [0, 0], max: [.nan, 100]}
