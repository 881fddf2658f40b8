# expect: 3: obstacles[0].circle.radius: circle: coordinates beyond +-1e9 units are not supported
bounds: {min: [0, 0], max: [100, 100]}
obstacles: [{circle: {center: [50, 50], radius: 1e12}}]
