# A real map at its own scale: MovingAI's room-64-64-8 (maps/real/movingai; rooms joined by one-cell
# doors, 1 unit per cell), 10 robots of radius 0.3 searching for 6 targets. The signal and the step
# budget are scaled to the map (the paper's a = 10, R = 100 fit a 1000-unit map).
map: real/movingai/room-64-64-8.map
seed: 1
swarm: {robots: 10, radius: 0.3, speed: 2, start: {random: true}}
targets: {random: 6}
signal: {a: 3, influence_radius: 12, capture_distance: 1, combine: max}
mission: {dt: 0.1, max_steps: 4000, max_steps_per_iteration: 200}
planner: {name: bug}
allocation: {solver: hungarian, cost: path_length}
