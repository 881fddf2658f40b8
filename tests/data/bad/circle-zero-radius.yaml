# expect: 4: obstacles[0].circle.radius: radius must be a finite number > 0
bounds: {min: [0, 0], max: [100, 100]}
obstacles:
  - circle: {center: [50, 50], radius: 0}
