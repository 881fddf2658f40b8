# expect: 3: targets.listed[0]: point [350, 150] lies outside the map bounds
map: {bounds: {min: [0, 0], max: [300, 300]}, obstacles: [{rect: {min: [100, 100], max: [200, 200]}}]}
targets: [[350, 150]]
