# Large swarms (issue 11): lazy against full allocation at 100 and 300 robots, Bug planner.
#   rbso bench bench/scale.yaml -j 1 --out out/bench/scale
# One run at a time (-j 1) so that wall times are not shared; the full evaluation of 300 robots
# takes minutes per run. The 1,000-robot scenario is bench/scale-1000.yaml (lazy only).
name: scale
scenarios: [../maps/swarm-100.yaml, ../maps/swarm-300.yaml]
seeds: [1, 2, 3]
configs:
  - {name: lazy, allocation: {evaluation: lazy}}
  - {name: full, allocation: {evaluation: full}}
