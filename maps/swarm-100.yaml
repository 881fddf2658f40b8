# Large-swarm scenario (issue 11): 100 robots and 50 targets on a 2000 x 2000 map with 80 random
# rectangles (the paper's obstacle density and sizes). The map was made by
#   rbso map generate --out maps/swarm-100-map.yaml --name swarm-100 --seed 100 --size 2000 2000 \
#     --count 80
# Everything else is the paper's (Table 2); step_scale is the default, 0.7 x the map side.
map: swarm-100-map.yaml
seed: 1
swarm: {robots: 100, radius: 5, speed: 10, start: {random: true}}
targets: {random: 50}
signal: {a: 10, influence_radius: 100, capture_distance: 10, combine: max}
mission: {dt: 0.1, max_steps: 20000, max_steps_per_iteration: 500}
strategy: {name: rbso, p_one: 0.4, p_center: 0.8}
planner: {name: bug}
allocation: {solver: hungarian, cost: path_length}
