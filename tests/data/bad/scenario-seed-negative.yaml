# expect: 3: seed: expected a non-negative integer
map: {bounds: {min: [0, 0], max: [100, 100]}}
seed: -4
