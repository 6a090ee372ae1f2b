name: seed3_default
description: DODA gain of the case-A agent of seed 3 on the unseen cases (a first look, issue 20).
cases: [B, C, D]
densities: [default]
profiles: [clean]
policies: [baseline, da+do]
simulations: 100
seed: 1
reference: baseline
trajectories: false
model: doda/models/case_a_seed3.model
