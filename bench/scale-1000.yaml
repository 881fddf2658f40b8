# 1,000 robots and 200 targets on a 10,000 x 10,000 map with 2,000 rectangles (issue 11), lazy
# allocation only (the full evaluation plans 1,000,000 pairs per iteration).
#   rbso bench bench/scale-1000.yaml -j 1 --out out/bench/scale-1000
name: scale-1000
scenarios: [../maps/swarm-1000.yaml]
seeds: [1]
configs:
  - {name: lazy, allocation: {evaluation: lazy}}
