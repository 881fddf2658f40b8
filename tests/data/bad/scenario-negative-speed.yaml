# expect: 3: swarm.speed: value -1 is outside (0, 1000000000]
map: {bounds: {min: [0, 0], max: [100, 100]}}
swarm: {speed: -1}
