# expect: 6: swarm.robots: only 
name: a
scenarios: [../../../maps/paper.yaml]
seeds: [1, 2]
configs:
  - {name: crowded, swarm: {robots: 6000}}
