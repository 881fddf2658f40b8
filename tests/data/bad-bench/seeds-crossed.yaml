# expect: 5: seeds.to: is smaller than seeds.from
name: a
scenarios: [../../../maps/paper.yaml]
seeds: {from: 9,
        to: 2}
configs: [{name: bug}]
