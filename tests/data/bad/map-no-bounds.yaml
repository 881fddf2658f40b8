# expect: 2: bounds: missing
obstacles: [{rect: {min: [1, 1], max: [2, 2]}}]
