# expect: 3: allocation.evaluation: 'sometimes' is not one of lazy, full
map: {bounds: {min: [0, 0], max: [300, 300]}}
allocation: {solver: hungarian, evaluation: sometimes}
