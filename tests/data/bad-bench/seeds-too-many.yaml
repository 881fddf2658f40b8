# expect: 4: seeds.to: more than 100,000 seeds
name: a
scenarios: [../../../maps/paper.yaml]
seeds: {from: 1, to: 9999999}
configs: [{name: a}]
