# expect: 4: faults.failures[0].step: expected an integer in [0, 1000]
map: {bounds: {min: [0, 0], max: [300, 300]}}
mission: {max_steps: 1000}
faults: {failures: [{robot: 0, step: 1001}]}
