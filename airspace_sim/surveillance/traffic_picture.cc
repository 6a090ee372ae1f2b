#include "airspace_sim/surveillance/traffic_picture.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "airspace_sim/random/counter_rng.h"

namespace atc {

TrafficPicture::TrafficPicture(const RouteNetwork& routes, SurveillanceModel model,
                               std::uint64_t run_seed, double update_interval_s)
    : routes_(&routes),
      model_(model),
      update_interval_s_(update_interval_s),
      key_seed_(CounterRng::derive_key(run_seed, RngPurpose::kSurveillance, model.seed, 0)) {}

TrackReport TrafficPicture::measure(const TrackReport& truth) const {
  TrackReport m = truth;
  if (model_.position_sigma_m == 0.0 && model_.speed_sigma_mps == 0.0) return m;
  CounterRng rng(key_seed_, RngPurpose::kSurveillance, truth.id, static_cast<std::uint64_t>(truth.step));
  m.along_track_m += model_.position_sigma_m * rng.normal();
  m.cross_track_m += model_.position_sigma_m * rng.normal();
  m.tas_mps = std::max(0.0, m.tas_mps + model_.speed_sigma_mps * rng.normal());
  const Route& r = routes_->route(m.route);
  const Eigen::Vector2d left(-r.direction.y(), r.direction.x());
  m.position_m = r.position_at(m.along_track_m) + left * m.cross_track_m;
  return m;
}

void TrafficPicture::update(std::int64_t step, std::span<const TrackReport> truth) {
  if (step <= last_step_) throw std::invalid_argument("TrafficPicture::update: steps must increase");
  last_step_ = step;

  std::map<AircraftId, std::vector<TrackReport>> history;
  std::map<AircraftId, TrackReport> received;
  tracks_.clear();
  const std::size_t keep = static_cast<std::size_t>(model_.delay_updates) + 1;
  for (const TrackReport& now : truth) {
    std::vector<TrackReport> h;
    if (auto it = history_.find(now.id); it != history_.end()) h = std::move(it->second);
    h.push_back(now);
    if (h.size() > keep) h.erase(h.begin(), h.end() - static_cast<std::ptrdiff_t>(keep));

    // The report delivered now is the measurement made `delay` updates ago.
    const std::int64_t measured_step = step - model_.delay_updates;
    std::optional<TrackReport> delivered;
    for (const TrackReport& r : h) {
      if (r.step == measured_step) delivered = r;
    }
    if (delivered && model_.loss_probability > 0.0) {
      CounterRng rng(key_seed_, RngPurpose::kSurveillance, now.id,
                     static_cast<std::uint64_t>(measured_step) ^ 0x4C4F5353ULL);  // "LOSS"
      if (rng.uniform01() < model_.loss_probability) {
        delivered.reset();
        ++reports_lost_;
      }
    }
    std::optional<TrackReport> last;
    if (delivered) {
      last = measure(*delivered);
    } else if (auto it = last_received_.find(now.id); it != last_received_.end()) {
      last = it->second;
    }
    if (last) {
      received[now.id] = *last;
      const std::int64_t age = step - last->step;
      const std::int64_t missed = age - model_.delay_updates;
      if (missed <= model_.max_coast_updates) {
        TrackReport shown = *last;
        if (missed > 0) {  // coast: where the tracker expects it at the delayed epoch
          shown.along_track_m += shown.tas_mps * update_interval_s_ * static_cast<double>(missed);
          const Route& r = routes_->route(shown.route);
          const Eigen::Vector2d left(-r.direction.y(), r.direction.x());
          shown.position_m = r.position_at(shown.along_track_m) + left * shown.cross_track_m;
        }
        tracks_.push_back(shown);
      }
    }
    history[now.id] = std::move(h);
  }
  history_ = std::move(history);
  last_received_ = std::move(received);
  std::sort(tracks_.begin(), tracks_.end(),
            [](const TrackReport& a, const TrackReport& b) { return a.id < b.id; });
}

}  // namespace atc
