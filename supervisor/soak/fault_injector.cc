#include "supervisor/soak/fault_injector.h"

#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <vector>

#include "airspace_sim/random/counter_rng.h"
#include "airspace_sim/util/format.h"
#include "airspace_sim/util/log.h"

namespace atc {

FaultInjector::FaultInjector(std::set<std::string> kinds, double every_s, double stop_s, double loss_pct, double loss_s,
                             std::uint64_t seed)
    : kinds_(std::move(kinds)), every_s_(every_s), stop_s_(stop_s), loss_pct_(loss_pct), loss_s_(loss_s),
      seed_(seed), next_(Clock::now() + seconds(every_s)) {}

FaultInjector::Clock::duration FaultInjector::seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

void FaultInjector::on_tick(int sim, const std::map<AircraftId, ManagedProcess*>& agents) {
  const auto now = Clock::now();
  std::lock_guard lock(mutex_);
  if (stopped_pid_ > 0 && now >= resume_at_) {
    ::kill(stopped_pid_, SIGCONT);  // one of this run's agents, by PID
    log_line("soak", fmt("fault: SIGCONT to pid %d", stopped_pid_));
    stopped_pid_ = 0;
    ++counts_.stops_resumed;
  }
  if (loss_on_ && now >= heal_at_) {
    set_loss(0.0);
    loss_on_ = false;
    ++counts_.losses_healed;
  }
  if (kinds_.empty() || now < next_ || agents.empty()) return;
  next_ = now + seconds(every_s_);
  CounterRng rng(seed_, RngPurpose::kSeedDerivation, static_cast<std::uint64_t>(fault_index_++));
  const std::vector<std::string> kinds(kinds_.begin(), kinds_.end());
  const std::string kind = kinds[rng.next_u64() % kinds.size()];
  auto it = agents.begin();
  std::advance(it, static_cast<long>(rng.next_u64() % agents.size()));
  if (kind == "kill") {
    log_line("soak", fmt("fault: SIGKILL to the agent of aircraft %u (pid %d), simulation %d", it->first,
                         it->second->pid(), sim));
    it->second->signal(SIGKILL);
    ++counts_.kills;
  } else if (kind == "stop" && stopped_pid_ == 0) {
    log_line("soak", fmt("fault: SIGSTOP to the agent of aircraft %u (pid %d) for %.0f s", it->first, it->second->pid(),
                         stop_s_));
    it->second->signal(SIGSTOP);
    stopped_pid_ = it->second->pid();
    resume_at_ = now + seconds(stop_s_);
    ++counts_.stops;
  } else if (kind == "loss" && !loss_on_) {
    set_loss(loss_pct_);
    loss_on_ = true;
    heal_at_ = now + seconds(loss_s_);
    ++counts_.losses;
  }
}

std::optional<FaultInjector::Clock::time_point> FaultInjector::next_tick() const {
  std::lock_guard lock(mutex_);
  std::optional<Clock::time_point> t;
  const auto earlier = [&](Clock::time_point x) { t = t ? std::min(*t, x) : x; };
  if (!kinds_.empty()) earlier(next_);
  if (stopped_pid_ > 0) earlier(resume_at_);
  if (loss_on_) earlier(heal_at_);
  return t;
}

void FaultInjector::on_simulation_end(int /*sim*/, const SimulationResult* r, const SupervisorCounters& c) {
  std::lock_guard lock(mutex_);
  counters_ = c;
  if (!r) ++failed_;
}

void FaultInjector::heal() {
  std::lock_guard lock(mutex_);
  if (stopped_pid_ > 0) {
    ::kill(stopped_pid_, SIGCONT);
    stopped_pid_ = 0;
    ++counts_.stops_resumed;
  }
  if (loss_on_) {
    set_loss(0.0);
    loss_on_ = false;
    ++counts_.losses_healed;
  }
}

FaultCounts FaultInjector::counts() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

SupervisorCounters FaultInjector::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

long FaultInjector::failed_simulations() const {
  std::lock_guard lock(mutex_);
  return failed_;
}

// Only inside the soak's own network namespace (--netns): its lo is ours.
// nftables drops a random share of UDP packets (this kernel has no netem).
void FaultInjector::set_loss(double pct) {
  const std::string cmd =
      pct > 0 ? fmt("nft add table inet atc_soak 2>/dev/null; nft flush table inet atc_soak; "
                    "nft add chain inet atc_soak in '{ type filter hook input priority 0; }' && "
                    "nft add rule inet atc_soak in meta l4proto udp numgen random mod 1000 '<' %d drop",
                    static_cast<int>(pct * 10.0 + 0.5))
              : std::string("nft delete table inet atc_soak 2>/dev/null");
  log_line("soak", std::string("fault: ") + (pct > 0 ? fmt("%g%% packet loss on lo", pct) : "loss healed"));
  if (std::system(cmd.c_str()) != 0 && pct > 0) log_line("soak", "nft failed: " + cmd);
}

}  // namespace atc
