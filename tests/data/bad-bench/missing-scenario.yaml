# expect: no-such-scenario.yaml:0:
name: a
scenarios: [no-such-scenario.yaml]
seeds: [1]
configs: [{name: bug}]
