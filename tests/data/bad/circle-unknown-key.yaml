# expect: 4: obstacles[0].circle.radious: unknown key
bounds: {min: [0, 0], max: [100, 100]}
obstacles:
  - circle: {center: [50, 50], radious: 3}
