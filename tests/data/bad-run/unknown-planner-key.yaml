# expect: 3: planner.range: unknown key
map: {bounds: {min: [0, 0], max: [300, 300]}, obstacles: [{rect: {min: [100, 100], max: [200, 200]}}]}
planner: {name: bug, range: 5}
