# expect: 3: repeats: unknown key
name: a
repeats: 3
scenarios: [../../../maps/paper.yaml]
seeds: [1]
configs: [{name: bug}]
