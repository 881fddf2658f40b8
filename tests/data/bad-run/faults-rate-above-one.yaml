# expect: 5: faults.failure_rate: value 1.5 is outside [0, 1]
map: {bounds: {min: [0, 0], max: [300, 300]}}
swarm: {robots: 5, radius: 2}
faults:
  failure_rate: 1.5
