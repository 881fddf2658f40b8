# expect: 3: swarm.speed: value 0 is outside (0, 1000000000]
map: {bounds: {min: [0, 0], max: [300, 300]}, obstacles: [{rect: {min: [100, 100], max: [200, 200]}}]}
swarm: {speed: 0}
