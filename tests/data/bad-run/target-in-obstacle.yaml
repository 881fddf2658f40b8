# expect: 3: targets.listed[0]: point [150, 150] lies inside obstacle 0
map: {bounds: {min: [0, 0], max: [300, 300]}, obstacles: [{rect: {min: [100, 100], max: [200, 200]}}]}
targets: [[150, 150]]
