# Large-swarm scenario (issue 11): 1000 robots and 200 targets on a 10000 x 10000 map with 2000 random
# rectangles (the paper's obstacle density and sizes). The map was made by
#   rbso map generate --out maps/swarm-1000-map.yaml --name swarm-1000 --seed 1000 --size 10000 10000 \
#     --count 2000
# Everything else is the paper's (Table 2); step_scale is the default, 0.7 x the map side.
map: swarm-1000-map.yaml
seed: 1
swarm: {robots: 1000, radius: 5, speed: 10, start: {random: true}}
targets: {random: 200}
signal: {a: 10, influence_radius: 100, capture_distance: 10, combine: max}
mission: {dt: 0.1, max_steps: 20000, max_steps_per_iteration: 500}
strategy: {name: rbso, p_one: 0.4, p_center: 0.8}
planner: {name: bug}
allocation: {solver: hungarian, cost: path_length}
