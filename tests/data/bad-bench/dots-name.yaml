# expect: 2: name: '..' is not a plain name
name: ..
scenarios: [../../../maps/paper.yaml]
seeds: [1]
configs: [{name: bug}]
