# The planners inside RBSO on the paper scenario (issue 6): rbso bench bench/paper-planners.yaml
name: paper-planners
scenarios: [../maps/paper.yaml]
seeds: {from: 1, to: 50}
configs:
  - {name: bug, planner: {name: bug}}
  - {name: rrtstar, planner: {name: rrtstar, time_limit: 0.05}}
  - {name: prm, planner: {name: prm}, allocation: {cost: path_length}}
  - {name: prmstar, planner: {name: prmstar}}
  - {name: geodesic, planner: {name: geodesic}}
  # The baseline: Bug driving, Euclidean distances as allocation costs (the paper's choice).
  - {name: bug_euclidean, planner: {name: bug}, allocation: {cost: euclidean}}
