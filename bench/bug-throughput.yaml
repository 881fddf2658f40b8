# Throughput of rbso bench (issue 6): the paper scenario with Bug over 100 seeds. Compare
#   rbso bench bench/bug-throughput.yaml -j 1 --out out/bench/tp-j1
#   rbso bench bench/bug-throughput.yaml -j 2 --out out/bench/tp-j2
name: bug-throughput
scenarios: [../maps/paper.yaml]
seeds: {from: 1, to: 100}
configs:
  - {name: bug, planner: {name: bug}}
