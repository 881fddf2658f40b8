# expect: 2: bounds: box: coordinates beyond +-1e9 units are not supported
bounds: {min: [0, 0], max: [1e20, 1e20]}
