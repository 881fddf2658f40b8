# expect: 3: strategy.name: unknown name 'bees'
map: {bounds: {min: [0, 0], max: [300, 300]}, obstacles: [{rect: {min: [100, 100], max: [200, 200]}}]}
strategy: {name: bees}
