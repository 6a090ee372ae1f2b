#pragma once
/// @file
/// Experience collection: episodes flown by the current network through the
/// same run_simulation() the runner uses, every decision recorded, then
/// rewarded (reward.h) and credited with GAE per aircraft.

#include <cstdint>
#include <memory>
#include <vector>

#include "airspace_sim/episode/episode.h"
#include "airspace_sim/reward/reward.h"
#include "doda/nn/parameters.h"

namespace atc::train {

struct Transition {
  Observation observation;
  AircraftId aircraft = 0;
  std::int64_t step = 0;
  Action action = Action::kHold;
  float log_prob = 0.0f;   // of the action under the rollout policy
  float value = 0.0f;      // critic's estimate at the time
  float reward = 0.0f;
  bool done = false;       // last decision of the aircraft
  float advantage = 0.0f;
  float return_ = 0.0f;
};

struct Episode {
  SimulationResult result;
  std::vector<Transition> transitions;  // grouped by aircraft, in step order
};

/// Flies one episode with `params` (dropout off, actions drawn from the
/// policy with the same draws as the "baseline" policy) and returns its
/// rewarded transitions, advantages and returns computed.
Episode collect_episode(const std::shared_ptr<const Sector>& sector, const nn::Parameters<float>& params,
                        std::uint64_t seed, int index, const EpisodeConfig& config, const RewardConfig& reward,
                        double gamma, double lambda);

/// Rewards and GAE for one aircraft's transitions (in step order), given how
/// its flight ended. Exposed for tests.
void credit_aircraft(std::vector<Transition*>& flight, FlightStatus outcome, double los_nm, const RewardConfig& reward,
                     double gamma, double lambda);

}  // namespace atc::train
