# expect: 2: map: 
map: ../nowhere/missing.yaml
