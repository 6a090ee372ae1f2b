name: density
description: >
  Paper Table III. Cases B, C, D at high density (2.6-3 min) and low density
  (6-10 min) with DA+DO and the plain agent, plus the non-learned references.
cases: [B, C, D]
densities: [high, low]
profiles: [clean]
policies: [da+do, baseline, hold, mvp]
simulations: 100
seed: 1
reference: baseline
