# The paper scenario (Yang et al., ICSI 2021, section 4 and Table 2): 20 robots and 10 targets in a
# 1000 x 1000 map with random rectangular obstacles. The map was made by
#   rbso map generate --out maps/paper-map.yaml --name paper-1000 --seed 2021 --count 20 \
#     --min-size 40 --max-size 160 --min-gap 30
map: paper-map.yaml
seed: 1
swarm: {robots: 20, radius: 5, speed: 10, start: {random: true}}
targets: {random: 10}
signal: {a: 10, influence_radius: 100, capture_distance: 10, combine: max}
mission: {dt: 0.1, max_steps: 20000, max_steps_per_iteration: 500}
strategy: {name: rbso, p_one: 0.4, p_center: 0.8}
planner: {name: bug}
allocation: {solver: hungarian, cost: path_length}
