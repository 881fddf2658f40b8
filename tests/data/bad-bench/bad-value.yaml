# expect: 6: swarm.robots: 
name: a
scenarios: [../../../maps/paper.yaml]
seeds: [1]
configs:
  - {name: x, swarm: {robots: -3}}
