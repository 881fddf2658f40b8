# expect: 3: seed: expected an integer in [0, 2^64 - 1]
map: {bounds: {min: [0, 0], max: [100, 100]}}
seed: -4
