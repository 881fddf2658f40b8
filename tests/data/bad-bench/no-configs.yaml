# expect: 5: configs: expected a non-empty list
name: a
scenarios: [../../../maps/paper.yaml]
seeds: [1]
configs: []
