# expect: 3: strategy.p_two: unknown key
map: {bounds: {min: [0, 0], max: [300, 300]}, obstacles: [{rect: {min: [100, 100], max: [200, 200]}}]}
strategy: {p_two: 0.5}
