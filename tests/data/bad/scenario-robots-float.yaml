# expect: 3: swarm.robots: expected an integer, got '2.5'
map: {bounds: {min: [0, 0], max: [100, 100]}}
swarm: {robots: 2.5}
