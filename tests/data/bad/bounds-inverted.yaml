# expect: 2: bounds: box is empty or inverted
bounds: {min: [100, 0], max: [0, 100]}
