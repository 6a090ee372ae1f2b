#pragma once
/// @file
/// DA's disturbed states: s_j = clip(s + e, 0, 1), e ~ U(-a, a) drawn
/// independently for every normalised component.

#include "airspace_sim/observation/observation.h"
#include "airspace_sim/random/counter_rng.h"
#include "doda/nn/state_batch.h"

namespace atc::doda {

/// Fills `batch` with `copies` copies of `obs`; when `amplitude` > 0 each
/// copy is disturbed with draws from `rng`, copy by copy, ownship features
/// first, then the intruder features column by column.
void make_disturbed_states(const Observation& obs, int copies, double amplitude, CounterRng& rng,
                           nn::StateBatch<float>& batch);

}  // namespace atc::doda
