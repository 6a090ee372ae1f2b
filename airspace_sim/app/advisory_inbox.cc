#include "airspace_sim/app/advisory_inbox.h"

#include <algorithm>

#include "idl/wire/sample_checks.h"

namespace atc {

bool AdvisoryInbox::set_agent(AircraftId id, std::uint32_t pid, std::uint32_t incarnation, bool retry_of_first) {
  const auto it = roster_.find(id);
  const bool same = it != roster_.end() && it->second.pid == pid && it->second.incarnation == incarnation;
  if (!same) roster_[id] = {pid, incarnation, false, retry_of_first};
  std::vector<std::pair<msg::SpeedAdvisory, WriterBinding>> again;
  again.swap(held_);
  for (const auto& [a, writer] : again) offer(a, writer);
  return !same;
}

void AdvisoryInbox::begin_step(std::int64_t step, std::span<const AircraftId> active) {
  step_ = step;
  active_.assign(active.begin(), active.end());
  std::sort(active_.begin(), active_.end());
  accepted_.clear();
  // Held advisories of earlier steps are stale now.
  std::erase_if(held_, [&](const auto& h) { return h.first.step() != step; });
}

std::string AdvisoryInbox::reject(const std::string& reason) {
  ++rejected_;
  ++reasons_[reason];
  return reason;
}

std::string AdvisoryInbox::judge(const msg::SpeedAdvisory& a) const {
  const auto agent = roster_.find(a.aircraft_id());
  if (agent->second.pid == 0) return "aircraft has no agent now";
  if (a.agent_pid() != agent->second.pid) {
    return "writer is not the agent of the aircraft";
  }
  if (a.agent_incarnation() != agent->second.incarnation) return "advisory of a replaced agent";
  return "";
}

std::string AdvisoryInbox::offer(const msg::SpeedAdvisory& a, WriterBinding writer) {
  if (std::string why = wire::check_advisory(a, run_id_, step_); !why.empty()) return reject(why);
  if (!std::binary_search(active_.begin(), active_.end(), a.aircraft_id())) {
    return reject("aircraft is not active");
  }
  // Roster or not: only a writer bound to the aircraft speaks for it.
  if (writer != a.aircraft_id()) return reject("writer is not the agent of the aircraft");
  if (use_roster_) {
    if (!roster_.contains(a.aircraft_id())) {  // the supervisor's entry is on its way
      held_.emplace_back(a, writer);
      return "";
    }
    if (std::string why = judge(a); !why.empty()) return reject(why);
  }
  if (const auto it = accepted_.find(a.aircraft_id()); it != accepted_.end()) {
    if (it->second == a) return "";  // the same sample delivered again: nothing new
    return reject("second advisory for the same step");
  }
  accepted_.emplace(a.aircraft_id(), a);
  if (auto it = roster_.find(a.aircraft_id()); it != roster_.end()) it->second.answered = true;
  return "";
}

bool AdvisoryInbox::waits_for(AircraftId id) const {
  const auto agent = roster_.find(id);
  if (agent == roster_.end()) return true;  // its first agent is being started
  const Agent& a = agent->second;
  return a.pid != 0 && (a.incarnation == 0 || a.answered || a.retry_of_first);
}

std::vector<AircraftId> AdvisoryInbox::awaited() const {
  std::vector<AircraftId> out;
  for (AircraftId id : active_) {
    if (waits_for(id) && !accepted_.contains(id)) out.push_back(id);
  }
  return out;
}

std::vector<AircraftId> AdvisoryInbox::without_agent() const {
  std::vector<AircraftId> out;
  for (AircraftId id : active_) {
    const auto agent = roster_.find(id);
    if (agent != roster_.end() && agent->second.pid == 0) out.push_back(id);
  }
  return out;
}

std::string AdvisoryInbox::why_awaited(AircraftId id) const {
  const auto agent = roster_.find(id);
  if (agent == roster_.end()) return "no roster entry for it yet";
  std::string why = "its agent is pid " + std::to_string(agent->second.pid) + "." +
                    std::to_string(agent->second.incarnation) + (agent->second.answered ? ", which answered before" : ", which never answered");
  for (const auto& h : held_) {
    if (h.first.aircraft_id() == id) why += "; an advisory from pid " + std::to_string(h.first.agent_pid()) + " awaits its roster entry";
  }
  return why;
}

bool AdvisoryInbox::complete() const { return awaited().empty(); }

const msg::SpeedAdvisory* AdvisoryInbox::advisory(AircraftId id) const {
  const auto it = accepted_.find(id);
  return it == accepted_.end() ? nullptr : &it->second;
}

}  // namespace atc
