# Is RBSO any good? (issue 16) RBSO against five baselines, Bug planner, path-length costs, on the
# paper scenario, the office floor (with the paper's swarm and signal) and a real MovingAI map
# (maps/room-search.yaml), 50 seeds each (the same placements for every strategy).
#   rbso bench bench/strategies.yaml -j 2 --out out/bench/strategies
# report.md and comparisons.csv: paired Wilcoxon tests (Holm-corrected), A12, median differences
# with bootstrap intervals; plots/*-runtime-distribution.svg: the empirical run-time distributions.
name: strategies
scenarios: [../maps/paper.yaml, ../maps/office.yaml, ../maps/room-search.yaml]
seeds: {from: 1, to: 50}
configs:
  - {name: rbso, strategy: {name: rbso}}
  - {name: pso, strategy: {name: pso}}
  - {name: gso, strategy: {name: gso}}
  - {name: levy, strategy: {name: levy}}
  - {name: sweep, strategy: {name: sweep}}
  - {name: random_walk, strategy: {name: random_walk}}
