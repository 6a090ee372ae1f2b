name: generalist
description: >
  Issue 20, item 5: the generalist (trained on procedural sectors only, cases
  A-D excluded by construction) on every case at default and high density,
  plain and with each DODA mode, beside hold and the MVP-style resolver, on
  the same seeds as the case-A agents' verdict cells.
cases: [A, B, C, D]
densities: [default, high]
profiles: [clean]
policies: [baseline, do, da, da+do, hold, mvp]
simulations: 100
seed: 1
reference: baseline
trajectories: false
model: doda/models/procedural_seed1.model
doda: {action: sample}
