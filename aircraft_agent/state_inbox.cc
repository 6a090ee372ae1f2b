#include "aircraft_agent/state_inbox.h"

#include <algorithm>

#include "idl/wire/mapping.h"
#include "idl/wire/sample_checks.h"

namespace atc {

std::string StateInbox::offer(const msg::RadarSweep& sweep) {
  const std::string why = check(sweep);
  if (!why.empty()) {
    ++rejected_;
    ++reasons_[why];
    return why;
  }
  auto& step = steps_[sweep.step()];
  for (const msg::AircraftState& s : sweep.reports()) step[s.aircraft_id()] = wire::from_msg(s);
  latest_step_ = std::max(latest_step_, sweep.step());
  return "";
}

std::string StateInbox::check(const msg::RadarSweep& sweep) const {
  if (sweep.run_id() != run_id_) return "sweep of another run (" + std::to_string(sweep.run_id()) + ")";
  if (sweep.step() < 0) return "negative step";
  std::int64_t previous_id = -1;
  for (const msg::AircraftState& s : sweep.reports()) {
    // Every agent checks every report each step: build text only on failure.
    const auto of = [&s] { return " (aircraft " + std::to_string(s.aircraft_id()) + ")"; };
    if (std::string why = wire::check_state(s, *sector_, run_id_); !why.empty()) return why + of();
    if (s.step() != sweep.step()) return "report of another step than its sweep" + of();
    if (static_cast<std::int64_t>(s.aircraft_id()) <= previous_id) return "reports not ascending by aircraft" + of();
    previous_id = s.aircraft_id();
  }
  return "";
}

bool StateInbox::has(std::int64_t step, std::uint32_t aircraft) const {
  const auto it = steps_.find(step);
  return it != steps_.end() && it->second.contains(aircraft);
}

std::vector<std::pair<std::int64_t, std::vector<TrackReport>>> StateInbox::take_steps(std::int64_t after,
                                                                                       std::int64_t upto) {
  std::vector<std::pair<std::int64_t, std::vector<TrackReport>>> out;
  for (auto it = steps_.begin(); it != steps_.end();) {
    if (it->first > upto) break;
    if (it->first > after) {
      std::vector<TrackReport> reports;
      for (const auto& [id, r] : it->second) reports.push_back(r);
      out.emplace_back(it->first, std::move(reports));
    }
    it = steps_.erase(it);
  }
  return out;
}

}  // namespace atc
