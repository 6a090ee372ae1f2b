name: noise
description: >
  Beyond the paper: the four agent variants when the traffic is seen through
  imperfect surveillance (QoS profiles deploy/qos/noisy.xml: 500 m position
  and 2.5 m/s speed error; lossy.xml: 20% of radar updates lost, tracks
  coasting, every report 12 s late), cases B, C, D at the default density.
cases: [B, C, D]
densities: [default]
profiles: [noisy, lossy]
policies: [da, do, da+do, baseline, hold, mvp]
simulations: 100
seed: 1
reference: baseline
