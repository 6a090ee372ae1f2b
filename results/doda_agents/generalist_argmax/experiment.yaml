name: generalist_argmax
description: >
  Issue 20, item 5: the generalist plain and with DA+DO when every pass (and
  the plain agent) takes its argmax action, on the cells and seeds of
  ../generalist (the non-learned references are there).
cases: [A, B, C, D]
densities: [default, high]
profiles: [clean]
policies: [baseline, da+do]
simulations: 100
seed: 1
reference: baseline
trajectories: false
model: doda/models/procedural_seed1.model
doda: {action: argmax}
