# expect: 3: swarm.radius: fits nowhere in the free space
map: {bounds: {min: [0, 0], max: [300, 300]}, obstacles: [{rect: {min: [100, 100], max: [200, 200]}}]}
swarm: {robots: 2, radius: 140}
