# expect: 3: allocation.cost: unknown name 'manhattan'
map: {bounds: {min: [0, 0], max: [300, 300]}, obstacles: [{rect: {min: [100, 100], max: [200, 200]}}]}
allocation: {cost: manhattan}
