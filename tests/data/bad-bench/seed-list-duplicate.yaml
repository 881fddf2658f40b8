# expect: 4: seeds[2]: seed 2 is listed twice
name: a
scenarios: [../../../maps/paper.yaml]
seeds: [1, 2, 2]
configs: [{name: bug}]
