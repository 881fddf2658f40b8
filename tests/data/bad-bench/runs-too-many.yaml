# expect: 4: seeds: 2 scenarios x 1 configs x 60000 seeds is more than 100,000 runs
name: a
scenarios: [../../../maps/paper.yaml, ../../../maps/office.yaml]
seeds: {from: 1, to: 60000}
configs: [{name: a}]
