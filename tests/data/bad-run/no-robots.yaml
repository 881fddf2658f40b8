# expect: 3: swarm.robots: value 0 is outside [1, 100000]
map: {bounds: {min: [0, 0], max: [300, 300]}, obstacles: [{rect: {min: [100, 100], max: [200, 200]}}]}
swarm: {robots: 0}
