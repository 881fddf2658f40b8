# expect: 4: targets.listed[0]: lies inside obstacle 0
map: {bounds: {min: [0, 0], max: [100, 100]},
      obstacles: [{rect: {min: [10, 10], max: [20, 20]}}]}
targets: [[15, 15]]
