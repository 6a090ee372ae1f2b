#include "airspace_sim/episode/episode.h"

#include <stdexcept>
#include <string>

#include "airspace_sim/surveillance/traffic_picture.h"

namespace atc {

SimulationResult run_simulation(std::shared_ptr<const Sector> sector, std::uint64_t seed, int index,
                                Policy& policy, const EpisodeConfig& config,
                                EpisodeObserver* observer) {
  World world(sector, seed);
  TrafficPicture picture(sector->routes(), config.surveillance, seed, sector->decision_interval_s());
  std::vector<SeparationEvent> violations;
  std::vector<TrackPoint> tracks;
  Observation obs;
  while (!world.finished()) {
    if (world.step() >= config.max_steps) {
      throw std::runtime_error("simulation " + std::to_string(index) + " (seed " + std::to_string(seed) +
                               ") did not finish within " + std::to_string(config.max_steps) + " steps");
    }
    const std::vector<TrackReport> truth = world.truth_reports();
    picture.update(world.step(), truth);
    for (const TrackReport& own : truth) {
      observe(*sector, config.observation, own, picture.tracks(), obs);
      const DecisionContext ctx{*sector, seed, own.id, world.step(), own, picture.tracks(), obs};
      const Decision d = policy.decide(ctx);
      if (observer) observer->on_decision(ctx, d);
      world.apply(own.id, d.action);
      if (config.record_tracks) {
        tracks.push_back(track_point(own));
      }
    }
    StepEvents events = world.advance();
    violations.insert(violations.end(), events.separation_losses.begin(), events.separation_losses.end());
    if (observer) observer->on_step(world, events);
  }
  SimulationResult result = summarize(world, index, seed, std::move(violations));
  result.tracks = std::move(tracks);
  result.reports_lost = picture.reports_lost();
  return result;
}

}  // namespace atc
