# expect: 6: strategy.p_uno: 
name: a
scenarios: [../../../maps/paper.yaml]
seeds: [1]
configs:
  - {name: x, strategy: {p_uno: 0.3}}
