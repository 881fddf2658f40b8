# expect: 6: planner.name: unknown name 'rrt_star'
name: a
scenarios: [../../../maps/paper.yaml]
seeds: [1]
configs:
  - {name: x, planner: {name: rrt_star}}
