# expect: 3: swarm.robot: unknown key (known: robots
map: {bounds: {min: [0, 0], max: [100, 100]}}
swarm: {robot: 20}
