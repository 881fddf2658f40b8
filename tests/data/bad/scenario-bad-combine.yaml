# expect: 3: signal.combine: unknown value 'mean'
map: {bounds: {min: [0, 0], max: [100, 100]}}
signal: {combine: mean}
