# expect: 6: configs[0].plannr: unknown key
name: a
scenarios: [../../../maps/paper.yaml]
seeds: [1]
configs:
  - {name: x, plannr: {name: bug}}
