# expect: 3: swarm.robots: value 0 is outside [1, 100000]
map: {bounds: {min: [0, 0], max: [100, 100]}}
swarm: {robots: 0}
