name: sensitivity_p_0.2
description: >
  Issue 20, item 4: the DA+DO gain of the shipped case-A agent (seed 1) over
  the plain agent when the execution-time dropout rate is p = 0.2, the other DODA parameters at the paper's values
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
doda: {p: 0.2}
