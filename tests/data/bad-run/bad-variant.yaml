# expect: 3: planner.variant: unknown value 'bug9'
map: {bounds: {min: [0, 0], max: [300, 300]}, obstacles: [{rect: {min: [100, 100], max: [200, 200]}}]}
planner: {name: bug, variant: bug9}
