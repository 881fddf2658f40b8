# expect: 3: colour: unknown key
name: x
colour: red
