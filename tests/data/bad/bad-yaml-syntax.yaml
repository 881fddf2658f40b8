# expect: 3: yaml: not valid YAML
bounds: {min: [0, 0], max: [100, 100]
obstacles: [
