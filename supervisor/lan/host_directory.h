#pragma once
/// @file
/// The hosts a supervisor can place processes on: every launcher heard on
/// atc/host_announce, alive while its announcements keep coming, and the
/// placement rule. Pure bookkeeping (no DDS): the LaunchClient feeds it.
///
/// Placement rule: among the live hosts with a free slot (processes this
/// supervisor placed there and that still run < the capacity the host
/// announced, and < its quota for one supervisor), the one with the lowest share used (placed / capacity);
/// ties go to the host name first in alphabetical order. A host silent for
/// longer than the host timeout is lost for good in this run: what ran
/// there is reported ended, and is placed again elsewhere.

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace atc {

struct HostInfo {
  std::string name;
  std::uint32_t launcher_pid = 0;
  std::uint64_t launcher_incarnation = 0;
  std::uint32_t capacity = 0;
  std::uint32_t quota = 0;             // of one supervisor; 0: the capacity
  std::uint32_t running_reported = 0;  // what the launcher says it runs
  int placed = 0;                      // this supervisor's processes running there
  bool lost = false;
  std::chrono::steady_clock::time_point last_heard;
};

class HostDirectory {
 public:
  using Clock = std::chrono::steady_clock;
  explicit HostDirectory(std::chrono::milliseconds host_timeout) : timeout_(host_timeout) {}

  /// An announcement. A new launcher incarnation of a lost host does not
  /// bring it back in this run (its processes were already re-placed).
  /// Returns true if a live host's launcher restarted (another incarnation):
  /// whatever it ran is gone.
  bool heard(const std::string& name, std::uint32_t pid, std::uint64_t incarnation, std::uint32_t capacity,
             std::uint32_t running, Clock::time_point now, std::uint32_t quota = 0);
  /// Marks hosts silent for longer than the timeout lost; returns their names.
  std::vector<std::string> expire(Clock::time_point now);
  /// When the next live host expires if it stays silent (none: no live host).
  std::optional<Clock::time_point> next_expiry() const;

  /// The host for the next process (the rule above), or nullopt if none has room.
  std::optional<std::string> place() const;
  void placed(const std::string& host, int delta);

  const HostInfo* find(const std::string& name) const;
  /// Names of the live hosts, in order.
  std::vector<std::string> alive() const;

 private:
  std::chrono::milliseconds timeout_;
  std::map<std::string, HostInfo> hosts_;
};

/// The processes this supervisor may place on `h` at once.
inline std::uint32_t slots_of(const HostInfo& h) { return h.quota > 0 && h.quota < h.capacity ? h.quota : h.capacity; }

}  // namespace atc
