name: unseen
description: >
  Paper Table II. The agent trained on case A flies the unseen cases B, C, D
  at the default density (3-6 min), with each DODA sub-module, both, and
  none; hold and the MVP-style resolver are the non-learned references.
cases: [B, C, D]
densities: [default]
profiles: [clean]
policies: [da, do, da+do, baseline, hold, mvp]
simulations: 100
seed: 1
reference: baseline
trajectories: true
