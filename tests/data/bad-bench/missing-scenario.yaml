# expect: 3: scenarios[0]: no such file
name: a
scenarios: [no-such-scenario.yaml]
seeds: [1]
configs: [{name: bug}]
