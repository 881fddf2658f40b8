# expect: 2: map: 
map: no-such-map.yaml
