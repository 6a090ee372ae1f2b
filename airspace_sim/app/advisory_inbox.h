#pragma once
/// @file
/// The advisories of one decision step, as airspace_sim receives them: which
/// active aircraft have a valid one, which agent process may speak for each
/// aircraft (the supervisor's roster), and what was rejected and why. A
/// writer speaks for the aircraft its binding names: the one literal
/// advisory partition of its publisher ("aircraft_N", idl/wire/security.h),
/// which with DDS-Security only agent N's permissions grant.
/// Nothing here touches DDS entities, so it is tested directly.

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "airspace_sim/traffic/aircraft.h"
#include "atc_msg/speed_advisory.h"

namespace atc {

class AdvisoryInbox final {
 public:
  /// With `use_roster` false (agents started by hand, no supervisor) any
  /// writer bound to an aircraft may answer for it, whatever its pid; the
  /// first valid advisory counts.
  AdvisoryInbox(std::uint64_t run_id, bool use_roster) : run_id_(run_id), use_roster_(use_roster) {}

  /// The agent process answering for `id`; pid 0 means none (its aircraft
  /// holds speed and is not waited for). A replacement (incarnation > 0) is
  /// waited for only once it has answered: until then its aircraft holds
  /// speed and the simulation goes on; but a `retry_of_first` (its
  /// predecessors were reached by no sweep and never answered) is waited
  /// for like a first agent. Advisories held back because the roster did
  /// not know the aircraft yet are re-offered. True if the entry changed.
  bool set_agent(AircraftId id, std::uint32_t pid, std::uint32_t incarnation, bool retry_of_first = false);

  /// Starts collecting for `step`, from the `active` aircraft.
  void begin_step(std::int64_t step, std::span<const AircraftId> active);

  /// The aircraft a writer is bound to (nullopt: none).
  using WriterBinding = std::optional<AircraftId>;

  /// Offers a received advisory and its writer's binding. Returns "" if it
  /// was taken or held back until the roster knows the aircraft, else the
  /// reason it was rejected (and counts it).
  std::string offer(const msg::SpeedAdvisory& a, WriterBinding writer);

  /// Every active aircraft that has an agent (or is awaiting one) has answered.
  bool complete() const;
  /// Active aircraft whose advisory is still awaited.
  std::vector<AircraftId> awaited() const;
  /// Active aircraft whose agent is gone (roster pid 0).
  std::vector<AircraftId> without_agent() const;
  /// Why the advisory of `id` is still awaited, for the log: what the roster
  /// says of its agent and whether an advisory is held for the roster.
  std::string why_awaited(AircraftId id) const;

  /// The accepted advisory of `id` for this step.
  const msg::SpeedAdvisory* advisory(AircraftId id) const;

  long rejected() const { return rejected_; }
  /// Rejections by reason, since construction.
  const std::map<std::string, long>& rejections() const { return reasons_; }

 private:
  struct Agent {
    std::uint32_t pid;
    std::uint32_t incarnation;
    bool answered = false;  // has had an advisory accepted
    bool retry_of_first = false;
  };
  bool waits_for(AircraftId id) const;
  std::string judge(const msg::SpeedAdvisory& a) const;
  std::string reject(const std::string& reason);

  std::uint64_t run_id_;
  bool use_roster_;
  std::int64_t step_ = -1;
  std::vector<AircraftId> active_;
  std::map<AircraftId, Agent> roster_;
  std::map<AircraftId, msg::SpeedAdvisory> accepted_;
  std::vector<std::pair<msg::SpeedAdvisory, WriterBinding>> held_;  // roster did not know the aircraft yet
  long rejected_ = 0;
  std::map<std::string, long> reasons_;
};

}  // namespace atc
