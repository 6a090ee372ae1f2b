#include "supervisor/lan/host_launcher.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "airspace_sim/random/counter_rng.h"
#include "airspace_sim/util/format.h"
#include "airspace_sim/util/log.h"
#include "airspace_sim/util/output_dir.h"
#include "idl/wire/node.h"
#include "idl/wire/reader_events.h"
#include "supervisor/process/child_process.h"
#include "supervisor/process/event_loop.h"
#include "supervisor/lan/launch_args.h"
#include "supervisor/lan/launch_client.h"

namespace atc {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Child {
  std::uint64_t run_id = 0;
  std::uint32_t incarnation = 0;
  std::unique_ptr<ChildProcess> process;
};

class Launcher {
 public:
  Launcher(const LauncherOptions& o, std::atomic<bool>& stop)
      : o_(o),
        stop_(stop),
        sim_binary_(o.sim_binary.empty() ? build_executable("airspace_sim/airspace_sim") : o.sim_binary),
        agent_binary_(o.agent_binary.empty() ? build_executable("aircraft_agent/aircraft_agent") : o.agent_binary) {
    if (o.host.empty() || o.host.size() > 64) throw std::invalid_argument("--host: a name of 1 to 64 characters");
    for (const std::string& b : {sim_binary_, agent_binary_}) {
      if (::access(b.c_str(), X_OK) != 0) throw std::invalid_argument("cannot execute " + b);
    }
    prepare_output_dir(o.log_dir, "--log-dir");
    // Differs per start on any host: supervisors ignore a restarted
    // launcher's old processes, and it ignores requests for its old self.
    incarnation_ = CounterRng::derive_key(static_cast<std::uint64_t>(::getpid()), RngPurpose::kSeedDerivation,
                                          static_cast<std::uint64_t>(Clock::now().time_since_epoch().count()), 0);
  }

  int run() {
    // One loop: requests and the supervisor's liveliness (DDS listener),
    // child exits (SIGCHLD), SIGINT/SIGTERM, the announcement timer and the
    // orphan grace period. Declared before the node (reader_events.h).
    EventLoop loop(stop_);
    wire::ReaderEvents events([&loop] { loop.notify(); });
    wire::Node node({.domain_id = o_.domain,
                     .qos_profile = o_.qos,
                     .name = "atc_launcher " + o_.host,
                     .security = {o_.keystore, wire::launcher_identity(o_.host)}});
    // In this host's partition: with DDS-Security only launcher_HOST may write there (security.h).
    announce_ = node.writer<msg::HostAnnounce>({}, {wire::host_partition(o_.host)});
    status_ = node.writer<msg::LaunchStatus>({}, {wire::host_partition(o_.host)});
    requests_ = node.reader<msg::LaunchRequest>();
    events.watch_data_and_liveliness(requests_.raw());
    log(fmt("host %s, capacity %d, domain %d, QoS %s, logs in %s", o_.host.c_str(), o_.capacity, o_.domain,
            o_.qos.c_str(), o_.log_dir.c_str()));
    auto next_announce = Clock::now();
    bool supervised = false;  // a supervisor's request writer was alive
    std::optional<Clock::time_point> unsupervised_since;
    std::vector<wire::Received<msg::LaunchRequest>> requests;
    while (!stop_.load()) {
      requests.clear();
      requests_.take(requests);
      for (const auto& r : requests) handle(r.data);
      reap();
      // A supervisor that is gone no longer stops what it started: do it here.
      eprosima::fastdds::dds::LivelinessChangedStatus live;
      requests_.raw()->get_liveliness_changed_status(live);
      if (live.alive_count > 0) {
        supervised = true;
        unsupervised_since.reset();
      } else if (supervised && !unsupervised_since) {
        unsupervised_since = Clock::now();
        log(fmt("supervisor out of reach; its processes keep running for %g s", o_.orphan_grace_s));
      }
      if (unsupervised_since && Clock::now() - *unsupervised_since > std::chrono::duration<double>(o_.orphan_grace_s)) {
        if (!children_.empty()) log(fmt("no supervisor for %g s: stopping %zu processes", o_.orphan_grace_s, children_.size()));
        stop_all();
        supervised = false;
        unsupervised_since.reset();
      }
      if (Clock::now() >= next_announce) {
        publish_announce();
        next_announce = Clock::now() + std::chrono::seconds(1);
      }
      auto deadline = next_announce;
      if (unsupervised_since) {
        deadline = std::min(deadline, *unsupervised_since + std::chrono::duration_cast<Clock::duration>(
                                                               std::chrono::duration<double>(o_.orphan_grace_s)) +
                                          std::chrono::milliseconds(1));
      }
      loop.wait(deadline);
    }
    log("stopping");
    stop_all();
    wire::exit_without_goodbye(0);  // see node.h: peers drop it after its lease
  }

 private:
  void log(const std::string& m) const { log_line("atc_launcher", m); }

  void publish_announce() {
    msg::HostAnnounce a;
    a.host(o_.host);
    a.launcher_pid(static_cast<std::uint32_t>(::getpid()));
    a.launcher_incarnation(incarnation_);
    a.capacity(static_cast<std::uint32_t>(o_.capacity));
    a.running(static_cast<std::uint32_t>(children_.size()));
    a.announce_seq(++announce_seq_);
    announce_.write(a);
  }

  void publish(const msg::LaunchRequest& r, msg::LaunchState state, const Child* c, const std::string& reason) {
    msg::LaunchStatus s;
    s.host(o_.host);
    s.process_key(r.process_key());
    s.run_id(r.run_id());
    s.incarnation(r.incarnation());
    s.state(state);
    if (c != nullptr && c->process) {
      s.pid(static_cast<std::uint32_t>(c->process->pid()));
      if (const auto& st = c->process->status()) {
        s.exit_code(st->code);
        s.exit_signal(st->signal);
        s.max_rss_kb(st->max_rss_kb);
        s.cpu_ms(st->cpu_ms);
      }
    }
    s.reason(reason);
    status_.write(s);
  }

  void handle(const msg::LaunchRequest& r) {
    if (r.host().to_string() != o_.host || r.launcher_incarnation() != incarnation_) return;  // not for this launcher
    auto it = children_.find(r.process_key());
    const bool same = it != children_.end() && it->second.run_id == r.run_id() && it->second.incarnation == r.incarnation();
    if (r.action() == msg::START) {
      if (same) return;  // a repeated request
      if (it != children_.end()) {  // an earlier run's or incarnation's process: superseded
        end_child(it);
      }
      start(r);
    } else if (same && r.action() == msg::SIGNAL) {
      it->second.process->signal(static_cast<int>(r.signal_number()));
    } else if (same && r.action() == msg::RELEASE) {
      end_child(it);
    }
  }

  void start(const msg::LaunchRequest& r) {
    const std::string name = r.log_name().to_string();
    if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..") {
      publish(r, msg::REFUSED, nullptr, "log_name must be a plain file name");
      return;
    }
    if (static_cast<int>(children_.size()) >= o_.capacity) {
      publish(r, msg::REFUSED, nullptr, fmt("at capacity (%d processes)", o_.capacity));
      return;
    }
    // The request's arguments through the allow-list, with this host's
    // profile, domain and keystore, and output files in its run directory.
    const fs::path dir = fs::path(o_.log_dir) / fmt("run_%llu", static_cast<unsigned long long>(r.run_id()));
    std::vector<std::string> asked;
    for (const auto& a : r.args()) asked.push_back(a.to_string());
    std::vector<std::string> vetted;
    const LaunchArgPolicy policy{o_.qos, o_.domain, o_.keystore, dir, {o_.allowed_dirs.begin(), o_.allowed_dirs.end()}};
    if (const std::string why = vet_launch_args(asked, policy, vetted); !why.empty()) {
      ++refused_args_;
      log(fmt("refused a request for run %llu, key %u (%ld refused so far): %s", static_cast<unsigned long long>(r.run_id()),
              r.process_key(), refused_args_, why.c_str()));
      publish(r, msg::REFUSED, nullptr, why);
      return;
    }
    std::vector<std::string> argv{r.program() == msg::AIRSPACE_SIM ? sim_binary_ : agent_binary_};
    argv.insert(argv.end(), vetted.begin(), vetted.end());
    try {
      fs::create_directories(dir);
      Child c{r.run_id(), r.incarnation(), std::make_unique<ChildProcess>(argv, (dir / name).string())};
      log(fmt("started %s for run %llu, key %u.%u (pid %d)", r.program() == msg::AIRSPACE_SIM ? "airspace_sim" : "aircraft_agent",
              static_cast<unsigned long long>(r.run_id()), r.process_key(), r.incarnation(), c.process->pid()));
      auto [it, ok] = children_.emplace(r.process_key(), std::move(c));
      requests_of_[r.process_key()] = r;
      publish(r, msg::STARTED, &it->second, "");
    } catch (const std::exception& e) {
      publish(r, msg::REFUSED, nullptr, e.what());
    }
  }

  void end_child(std::map<std::uint32_t, Child>::iterator it) {
    it->second.process->stop();
    publish(requests_of_[it->first], msg::ENDED, &it->second, "");
    requests_of_.erase(it->first);
    children_.erase(it);
  }

  void reap() {
    for (auto it = children_.begin(); it != children_.end();) {
      if (it->second.process->poll()) {
        publish(requests_of_[it->first], msg::ENDED, &it->second, "");
        requests_of_.erase(it->first);
        it = children_.erase(it);
      } else {
        ++it;
      }
    }
  }

  void stop_all() {
    for (auto& [key, c] : children_) c.process->signal(SIGTERM);  // all at once, then wait for each
    while (!children_.empty()) end_child(children_.begin());
  }

  const LauncherOptions& o_;
  std::atomic<bool>& stop_;
  std::string sim_binary_, agent_binary_;
  std::uint64_t incarnation_ = 0;
  std::uint64_t announce_seq_ = 0;
  long refused_args_ = 0;  // requests refused for their arguments
  wire::Writer<msg::HostAnnounce> announce_;
  wire::Writer<msg::LaunchStatus> status_;
  wire::Reader<msg::LaunchRequest> requests_;
  std::map<std::uint32_t, Child> children_;              // by process key
  std::map<std::uint32_t, msg::LaunchRequest> requests_of_;  // the START of each child
};

}  // namespace

int run_launcher(const LauncherOptions& options, std::atomic<bool>& stop) {
  std::unique_ptr<Launcher> l;
  try {
    l = std::make_unique<Launcher>(options, stop);
  } catch (const std::exception& e) {
    log_line("atc_launcher", std::string("configuration: ") + e.what());
    return 2;
  }
  return l->run();
}

}  // namespace atc
