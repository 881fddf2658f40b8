# expect: 4: faults.failures[1].robot: expected an integer in [0, 19]
map: {bounds: {min: [0, 0], max: [300, 300]}}
swarm: {robots: 20, radius: 2}
faults: {failures: [{robot: 3, step: 10}, {robot: 20, step: 5}]}
