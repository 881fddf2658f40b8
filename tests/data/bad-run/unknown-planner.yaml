# expect: 3: planner.name: unknown name 'rrtstarr'
map: {bounds: {min: [0, 0], max: [300, 300]}, obstacles: [{rect: {min: [100, 100], max: [200, 200]}}]}
planner: {name: rrtstarr}
