# expect: 3: bounds: duplicate key
bounds: {min: [0, 0], max: [100, 100]}
bounds: {min: [0, 0], max: [50, 50]}
