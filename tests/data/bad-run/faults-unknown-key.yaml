# expect: 4: faults.noise: unknown key (known: failures, failure_rate, sensor_noise)
map: {bounds: {min: [0, 0], max: [300, 300]}}
faults:
  noise: 0.1
