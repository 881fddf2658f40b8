# expect: 2: bounds: expected a mapping
bounds: [0, 0, 100, 100]
