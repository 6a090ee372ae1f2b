name: verdict_sample_seed5
description: >
  Issue 20, item 3: DODA and its sub-modules against the plain agent, for the
  case-A agent of training seed 5, on the unseen cases at default and high
  density, every pass (and the plain agent) taking its action by "sample".
cases: [B, C, D]
densities: [default, high]
profiles: [clean]
policies: [baseline, do, da, da+do]
simulations: 100
seed: 1
reference: baseline
trajectories: false
model: doda/models/case_a_seed5.model
doda: {action: sample}
