name: case_a
description: >
  Reference: the training case A at the default density, every policy.
cases: [A]
densities: [default]
profiles: [clean]
policies: [da, do, da+do, baseline, hold, mvp]
simulations: 100
seed: 1
reference: baseline
trajectories: true
