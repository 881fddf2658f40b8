# A small experiment for the tests: two configs, a shortened paper mission, six seeds.
name: small-test
scenarios: [../../../maps/paper.yaml]
seeds: {from: 1, to: 6}
configs:
  - {name: bug, planner: {name: bug}, mission: {max_steps: 3000}}
  - name: geodesic_euclid
    planner: {name: geodesic}
    allocation: {cost: euclidean}
    mission: {max_steps: 3000}
