# expect: 3: mission.dt: value 0 is outside (0, inf)
map: {bounds: {min: [0, 0], max: [100, 100]}}
mission: {dt: 0}
