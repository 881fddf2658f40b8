# expect: 2: bounds.max: missing
bounds: {min: [0, 0]}
