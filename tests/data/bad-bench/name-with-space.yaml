# expect: 2: name: 'paper planners' is not a plain name
name: paper planners
scenarios: [../../../maps/paper.yaml]
seeds: [1]
configs: [{name: bug}]
