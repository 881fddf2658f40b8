# expect: 7: configs[1].name: config 'bug' is defined twice
name: a
scenarios: [../../../maps/paper.yaml]
seeds: [1]
configs:
  - {name: bug, planner: {name: bug}}
  - {name: bug, planner: {name: bug2}}
