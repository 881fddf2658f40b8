# expect: 3: mission.dt: value -0.1 is outside (0, inf)
map: {bounds: {min: [0, 0], max: [300, 300]}, obstacles: [{rect: {min: [100, 100], max: [200, 200]}}]}
mission: {dt: -0.1}
