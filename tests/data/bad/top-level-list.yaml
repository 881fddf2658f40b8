# expect: 2: yaml: expected a mapping of keys at the top level
- [0, 0]
