# Variants of RBSO beyond the paper (issue 16), on the paper scenario. Chosen on seeds 1-100
# (README "Variants beyond the paper" lists what was tried there); measured here on seeds 101-300,
# which took no part in the choice, the same placements for every config.
#   rbso bench bench/rbso-variants.yaml -j 2 --out out/bench/rbso-variants
name: rbso-variants
scenarios: [../maps/paper.yaml]
seeds: {from: 101, to: 300}
configs:
  - {name: paper, strategy: {name: rbso}}
  - {name: reflect, strategy: {name: rbso, boundary: reflect}}
  - {name: one_group, strategy: {name: rbso, p_one: 1.0}}
  - {name: one_group_reflect, strategy: {name: rbso, p_one: 1.0, boundary: reflect}}
