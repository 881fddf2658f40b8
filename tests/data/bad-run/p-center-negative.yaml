# expect: 3: strategy.p_center: value -0.1 is outside [0, 1]
map: {bounds: {min: [0, 0], max: [300, 300]}, obstacles: [{rect: {min: [100, 100], max: [200, 200]}}]}
strategy: {p_center: -0.1}
