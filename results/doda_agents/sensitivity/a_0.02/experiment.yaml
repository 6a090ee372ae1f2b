name: sensitivity_a_0.02
description: >
  Issue 20, item 4: the DA+DO gain of the shipped case-A agent (seed 1) over
  the plain agent when the state noise amplitude is a = 0.02, the other DODA parameters at the paper's values
  (n = m = 5, p = 0.2, a = 0.1).
cases: [B, C]
densities: [default]
profiles: [clean]
policies: [baseline, da+do]
simulations: 100
seed: 1
reference: baseline
trajectories: false
model: doda/models/d2mav_a_case_a.model
doda: {a: 0.02}
