# Faults (issue 14 §5): the paper's redundancy claim made measurable. The paper scenario over 50
# seeds with robots failing at random times, and with noisy readings.
#   rbso bench bench/faults.yaml -j 2 --out out/bench/faults
# A failure rate p per robot per step makes a fraction 1 - (1 - p)^T of the robots fail within T
# steps; the rates below are those that give 10, 25 and 50 % within the step budget T_g = 20,000
# (a mission that ends earlier sees fewer failures: results.json lists each one).
# sensor_noise is the standard deviation of the Gaussian noise on every reading. The paper's signal
# (a = 10) reads 0.0564 at a target, 0.0510 at the capture distance and 0.0208 at the influence
# radius, and falls by 1 % per unit of distance: noise 1e-3 blurs a reading by about 2-5 units.
name: faults
scenarios: [../maps/paper.yaml]
seeds: {from: 1, to: 50}
configs:
  - {name: none, faults: {failure_rate: 0}}
  - {name: fail-10pc, faults: {failure_rate: 5.26801e-6}}
  - {name: fail-25pc, faults: {failure_rate: 1.43840e-5}}
  - {name: fail-50pc, faults: {failure_rate: 3.46568e-5}}
  - {name: noise-1e-4, faults: {sensor_noise: 1e-4}}
  - {name: noise-1e-3, faults: {sensor_noise: 1e-3}}
