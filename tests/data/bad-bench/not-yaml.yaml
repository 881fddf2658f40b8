# expect: 4: yaml: not valid YAML
name: a
scenarios: [../../../maps/paper.yaml
seeds: [1]
