#pragma once
/// @file
/// One simulation flown in-process: the radar update, the traffic picture,
/// each aircraft's observation and decision, the world's step, repeated
/// until every aircraft has exited or lost separation. The distributed
/// runtime performs the same sequence across processes.

#include <cstdint>
#include <memory>

#include "airspace_sim/episode/simulation_result.h"
#include "airspace_sim/observation/observation.h"
#include "airspace_sim/policy/policy.h"
#include "airspace_sim/surveillance/surveillance_model.h"

namespace atc {

struct EpisodeConfig {
  ObservationConfig observation;
  SurveillanceModel surveillance;
  std::int64_t max_steps = 20000;  // guard: 66 simulated hours
  bool record_tracks = false;      // keep positions for trajectory plots
};

/// Sees every decision and step of an episode (training, logs, tests).
class EpisodeObserver {
 public:
  virtual ~EpisodeObserver() = default;
  virtual void on_decision(const DecisionContext& /*ctx*/, const Decision& /*decision*/) {}
  virtual void on_step(const World& /*world*/, const StepEvents& /*events*/) {}
};

/// Flies simulation `index` with `seed` under `policy`. Throws
/// std::runtime_error if it does not finish within config.max_steps.
SimulationResult run_simulation(std::shared_ptr<const Sector> sector, std::uint64_t seed, int index,
                                Policy& policy, const EpisodeConfig& config,
                                EpisodeObserver* observer = nullptr);

}  // namespace atc
