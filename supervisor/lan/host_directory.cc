#include "supervisor/lan/host_directory.h"

#include <algorithm>

namespace atc {

bool HostDirectory::heard(const std::string& name, std::uint32_t pid, std::uint64_t incarnation,
                          std::uint32_t capacity, std::uint32_t running, Clock::time_point now, std::uint32_t quota) {
  auto [it, fresh] = hosts_.try_emplace(name);
  HostInfo& h = it->second;
  if (!fresh && h.lost) return false;
  if (fresh) h.name = name;
  const bool restarted = !fresh && h.launcher_incarnation != incarnation;
  if (restarted) h.placed = 0;  // the caller ends what ran there
  h.launcher_pid = pid;
  h.launcher_incarnation = incarnation;
  h.capacity = capacity;
  h.quota = quota;
  h.running_reported = running;
  h.last_heard = now;
  return restarted;
}

std::vector<std::string> HostDirectory::expire(Clock::time_point now) {
  std::vector<std::string> lost;
  for (auto& [name, h] : hosts_) {
    if (!h.lost && now - h.last_heard > timeout_) {
      h.lost = true;
      lost.push_back(name);
    }
  }
  return lost;
}

std::optional<HostDirectory::Clock::time_point> HostDirectory::next_expiry() const {
  std::optional<Clock::time_point> next;
  for (const auto& [name, h] : hosts_) {
    if (h.lost) continue;
    const Clock::time_point t = h.last_heard + timeout_ + std::chrono::milliseconds(1);  // expire() needs "more than"
    if (!next || t < *next) next = t;
  }
  return next;
}

std::optional<std::string> HostDirectory::place() const {
  const HostInfo* best = nullptr;
  for (const auto& [name, h] : hosts_) {  // in name order: ties keep the first
    if (h.lost || slots_of(h) == 0 || h.placed >= static_cast<int>(slots_of(h))) continue;
    if (best == nullptr ||
        static_cast<double>(h.placed) / slots_of(h) < static_cast<double>(best->placed) / slots_of(*best)) {
      best = &h;
    }
  }
  if (best == nullptr) return std::nullopt;
  return best->name;
}

void HostDirectory::placed(const std::string& host, int delta) {
  auto it = hosts_.find(host);
  if (it != hosts_.end()) it->second.placed = std::max(0, it->second.placed + delta);
}

const HostInfo* HostDirectory::find(const std::string& name) const {
  auto it = hosts_.find(name);
  return it == hosts_.end() ? nullptr : &it->second;
}

std::vector<std::string> HostDirectory::alive() const {
  std::vector<std::string> names;
  for (const auto& [name, h] : hosts_) {
    if (!h.lost) names.push_back(name);
  }
  return names;
}

}  // namespace atc
