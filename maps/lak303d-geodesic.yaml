# Geodesic costs on a real game map (issue 12): 50 robots and 20 targets on the MovingAI map
# lak303d (194 x 194 cells of side 1; maps/real/SOURCES.md), robots of radius 0.3 driving exact
# shortest paths (planner and cost model `geodesic`). The signal and speeds are the paper's scaled
# to the map: influence radius 20 cells, capture distance 1, speed 2 cells/s.
map: real/movingai/lak303d.map
seed: 1
swarm: {robots: 50, radius: 0.3, speed: 2, start: {random: true}}
targets: {random: 20}
signal: {a: 10, influence_radius: 20, capture_distance: 1, combine: max}
mission: {dt: 0.1, max_steps: 20000, max_steps_per_iteration: 500}
strategy: {name: rbso, p_one: 0.4, p_center: 0.8}
planner: {name: geodesic}
allocation: {solver: hungarian, cost: geodesic}
