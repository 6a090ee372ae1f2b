name: distributed
description: >
  Case B at the default density, the four agent variants, through the
  distributed runtime (supervisor, airspace_sim, one aircraft_agent process
  per aircraft, lockstep over Fast DDS on 127.0.0.1). Seeds 1..20: the same
  simulations as the first 20 of each results/unseen cell of case B.
runtime: distributed
cases: [B]
densities: [default]
profiles: [clean]
policies: [da, do, da+do, baseline]
simulations: 20
seed: 1
reference: baseline
domain: 90
