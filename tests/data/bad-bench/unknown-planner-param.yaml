# expect: 7: planner.rang: unknown parameter of rrtstar
name: a
scenarios: [../../../maps/paper.yaml]
seeds: [1]
configs:
  - name: x
    planner: {name: rrtstar, rang: 50}
