# expect: 3: allocation.evaluation: lazy needs the optimal solver (hungarian)
map: {bounds: {min: [0, 0], max: [300, 300]}}
allocation: {solver: greedy, evaluation: lazy}
