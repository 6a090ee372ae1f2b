#include "supervisor/lan/host_launcher.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>

#include "airspace_sim/random/counter_rng.h"
#include "airspace_sim/util/data_dir.h"
#include "airspace_sim/util/format.h"
#include "airspace_sim/util/log.h"
#include "airspace_sim/util/output_dir.h"
#include "idl/wire/agent_minting.h"
#include "idl/wire/node.h"
#include "idl/wire/reader_events.h"
#include "supervisor/process/child_process.h"
#include "supervisor/process/event_loop.h"
#include "supervisor/process/spawner_client.h"
#include "supervisor/lan/launch_args.h"
#include "supervisor/lan/launch_client.h"
#include "supervisor/lan/start_ledger.h"

namespace atc {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using eprosima::fastrtps::rtps::GUID_t;

/// Runs remembered with their owner, at most (the least recently used go first).
constexpr std::size_t kRunsRemembered = 4096;
/// Refusals answered on atc/launch_status per second at most (a burst of
/// twice that): a flood of bad requests must not push the statuses of real
/// processes out of the keyed history.
constexpr double kRefusalStatusesPerSecond = 10.0;
/// Refusals logged one by one; after that, only the first of each kind,
/// action and program from each requester, and a count every 10 s.
constexpr long kRefusalsLoggedInFull = 50;

struct Child {
  std::string principal;  // whose quota it counts against
  GUID_t writer;          // the request writer that started it
  msg::LaunchRequest start;
  std::unique_ptr<ChildProcess> process;
};
using ChildKey = std::pair<std::string, std::uint32_t>;  // requester, process key

class Launcher {
 public:
  Launcher(const LauncherOptions& o, std::atomic<bool>& stop)
      : o_(o),
        stop_(stop),
        quota_(o.quota > 0 ? std::min(o.quota, o.capacity) : (o.capacity + 1) / 2) {
    config_.sim_binary = o.sim_binary.empty() ? build_executable("airspace_sim/airspace_sim") : o.sim_binary;
    config_.agent_binary = o.agent_binary.empty() ? build_executable("aircraft_agent/aircraft_agent") : o.agent_binary;
    config_.qos = o.qos;
    config_.domain = o.domain;
    config_.keystore = o.keystore;
    if (o.host.empty() || o.host.size() > 64) throw std::invalid_argument("--host: a name of 1 to 64 characters");
    for (const std::string& b : {config_.sim_binary, config_.agent_binary}) {
      if (::access(b.c_str(), X_OK) != 0) throw std::invalid_argument("cannot execute " + b);
    }
    // The shipped scenarios and models first, then the directories given.
    config_.scenario_dirs.push_back(data_path(DataItem::kScenarios));
    config_.model_dirs.push_back(data_path(DataItem::kModels));
    for (const std::string& d : o.scenario_dirs) config_.scenario_dirs.push_back(checked_dir(d, "--scenario-dir"));
    for (const std::string& d : o.model_dirs) config_.model_dirs.push_back(checked_dir(d, "--model-dir"));
    prepare_output_dir(o.log_dir, "--log-dir");
    // Secure: each agent it starts gets an identity of its own, minted with
    // this host's minting CA (idl/wire/agent_minting.h), in its log directory.
    minter_ = std::make_unique<wire::AgentMinter>(o.keystore, wire::launcher_identity(o.host),
                                                  fs::path(o.log_dir) / "identities");
    // Agents are forked from a spawner that keeps the libraries, and each
    // scenario and model it was asked for, loaded (spawner_client.h); an
    // agent binary of the operator's own is exec'd. Also makes this process
    // the agents' subreaper, so they stay its children to wait and signal.
    if (o.agent_binary.empty()) {
      spawner_ = std::make_unique<SpawnerClient>(
          SpawnerConfig{.agent_binary = config_.agent_binary,
                        .preload_args = {},  // each run's scenario and model loaded on its first request
                        .shown_args = {"--domain", std::to_string(o.domain)},
                        .log_path = (fs::path(o.log_dir) / "spawner.log").string(),
                        .who = "atc_launcher " + o.host});
      log(fmt("agent start: fork, from a spawner (pid %d; --agent-binary to exec each)", static_cast<int>(spawner_->pid())));
    }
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
    wire::NodeOptions node_options{.domain_id = o_.domain,
                                   .qos_profile = o_.qos,
                                   .name = "atc_launcher " + o_.host,
                                   .security = {o_.keystore, wire::launcher_identity(o_.host)}};
    if (!o_.keystore.empty()) {
      // DDS-Security's builtin logging plugin: what Fast DDS's security
      // plugins report (failed handshakes, access denied) into a file of
      // this host's log directory, since the application is told little.
      const std::string file = (fs::path(o_.log_dir) / "dds_security.log").string();
      node_options.adjust_participant = [file](wire::dds::DomainParticipantQos& q) {
        auto& p = q.properties().properties();
        p.emplace_back("dds.sec.log.plugin", "builtin.DDS_LogTopic");
        // Warnings and worse: a failed handshake is a warning, one per attempt.
        p.emplace_back("dds.sec.log.builtin.DDS_LogTopic.logging_level", "WARNING_LEVEL");
        p.emplace_back("dds.sec.log.builtin.DDS_LogTopic.log_file", file);
      };
    }
    wire::Node node(node_options);
    node_ = &node;
    // In this host's partition: with DDS-Security only launcher_HOST may write there (security.h).
    announce_ = node.writer<msg::HostAnnounce>({}, {wire::host_partition(o_.host)});
    status_ = node.writer<msg::LaunchStatus>({}, {wire::host_partition(o_.host)});
    requests_ = node.reader<msg::LaunchRequest>();
    events.watch_data_and_liveliness(requests_.raw());
    std::string dirs;
    for (const auto& d : config_.scenario_dirs) dirs += " " + d.string();
    dirs += "; models:";
    for (const auto& d : config_.model_dirs) dirs += " " + d.string();
    log(fmt("host %s, capacity %d, quota %d per supervisor, domain %d, QoS %s, logs in %s, scenarios:%s", o_.host.c_str(),
            o_.capacity, quota_, o_.domain, o_.qos.c_str(), o_.log_dir.c_str(), dirs.c_str()));
    auto next_announce = Clock::now();
    auto next_count_log = Clock::now() + std::chrono::seconds(10);
    bool supervised = false;  // a supervisor's request writer was alive
    std::optional<Clock::time_point> unsupervised_since;
    std::vector<wire::Received<msg::LaunchRequest>> requests;
    while (!stop_.load()) {
      requests.clear();
      requests_.take(requests);
      for (const auto& r : requests) handle(r);
      reap();
      // A supervisor that is gone no longer stops what it started: do it
      // here. All of them out of reach (no live request writer), or one
      // whose request writer is gone from discovery (stop_orphans).
      eprosima::fastdds::dds::LivelinessChangedStatus live;
      requests_.raw()->get_liveliness_changed_status(live);
      if (live.alive_count > 0) {
        supervised = true;
        unsupervised_since.reset();
      } else if (supervised && !unsupervised_since) {
        unsupervised_since = Clock::now();
        log(fmt("supervisor out of reach; its processes keep running for %g s", o_.orphan_grace_s));
      }
      const auto grace = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o_.orphan_grace_s));
      if (unsupervised_since && Clock::now() - *unsupervised_since > grace) {
        if (!children_.empty()) log(fmt("no supervisor for %g s: stopping %zu processes", o_.orphan_grace_s, children_.size()));
        stop_all();
        supervised = false;
        unsupervised_since.reset();
      }
      const std::optional<Clock::time_point> next_orphan = stop_orphans(grace);
      if (Clock::now() >= next_announce) {
        publish_announce();
        next_announce = Clock::now() + std::chrono::seconds(1);
      }
      if (Clock::now() >= next_count_log) {
        if (refused_total_ != refused_logged_total_) log(refusal_summary("refused so far"));
        refused_logged_total_ = refused_total_;
        if (!o_.keystore.empty() && node.peers_unauthenticated() != failed_logged_) log(authentication_summary());
        failed_logged_ = node.peers_unauthenticated();
        next_count_log = Clock::now() + std::chrono::seconds(10);
      }
      auto deadline = next_announce;
      if (unsupervised_since) deadline = std::min(deadline, *unsupervised_since + grace + std::chrono::milliseconds(1));
      if (next_orphan) deadline = std::min(deadline, *next_orphan);
      loop.wait(deadline);
    }
    log("stopping");
    stop_all();
    log(refusal_summary("refused"));
    log(fmt("repeated STARTs ignored: %ld", handled_.repeats()));
    if (!o_.keystore.empty()) log(authentication_summary());
    wire::exit_without_goodbye(0);  // see node.h: peers drop it after its lease
  }

 private:
  void log(const std::string& m) const { log_line("atc_launcher", m); }

  static fs::path checked_dir(const std::string& d, const char* option) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) throw std::invalid_argument(std::string(option) + " " + d + ": not a directory");
    return fs::canonical(d);
  }

  /// The requester's principal: its certificate's subject with DDS-Security
  /// (access control has checked that it may publish requests at all),
  /// plain the participant itself.
  std::string principal_of(const std::string& requester, const GUID_t& writer) const {
    if (!o_.keystore.empty()) {
      if (const auto subject = node_->participant_subject(writer.guidPrefix)) return *subject;
    }
    return "participant " + requester;
  }

  /// Access control drops a non-supervisor's requests inside Fast DDS,
  /// before this loop sees them; what Fast DDS 2.9 tells the application is
  /// each failed authentication (wrong CA, expired, revoked, bad
  /// handshake). The security plugins' own log is dds_security.log.
  std::string authentication_summary() const {
    return fmt("participants refused by authentication: %ld (%ld failed handshakes; see %s/dds_security.log)",
               node_->peers_unauthenticated_distinct(), node_->peers_unauthenticated(), o_.log_dir.c_str());
  }

  std::string refusal_summary(const char* what) const {
    std::string s = fmt("%s %ld requests", what, refused_total_);
    if (refused_total_ == 0) return s;
    s += ":";
    for (int k = 1; k < kRefusalKinds; ++k) {
      if (refused_[k] > 0) s += fmt(" %ld %s,", refused_[k], refusal_name(static_cast<Refusal>(k)));
    }
    s.pop_back();
    return s;
  }

  void publish_announce() {
    msg::HostAnnounce a;
    a.host(o_.host);
    a.launcher_pid(static_cast<std::uint32_t>(::getpid()));
    a.launcher_incarnation(incarnation_);
    a.capacity(static_cast<std::uint32_t>(o_.capacity));
    a.quota(static_cast<std::uint32_t>(quota_));
    a.running(static_cast<std::uint32_t>(children_.size()));
    a.announce_seq(++announce_seq_);
    announce_.write(a);
  }

  void publish(const msg::LaunchRequest& r, const std::string& requester, msg::LaunchState state, const Child* c,
               const std::string& reason) {
    msg::LaunchStatus s;
    s.host(o_.host);
    s.process_key(r.process_key());
    s.run_id(r.run_id());
    s.incarnation(r.incarnation());
    s.state(state);
    s.requester(requester);
    if (c != nullptr && c->process) {
      s.pid(static_cast<std::uint32_t>(c->process->pid()));
      if (const auto& st = c->process->status()) {
        s.exit_code(st->code);
        s.exit_signal(st->signal);
        s.max_rss_kb(st->max_rss_kb);
        s.cpu_ms(st->cpu_ms);
      }
    }
    s.reason(reason.substr(0, 256));
    s.refused_total(static_cast<std::uint64_t>(refused_total_));
    status_.write(s);
  }

  /// Counts, logs and (within the rate) answers a refused request.
  void refuse(const msg::LaunchRequest& r, const std::string& requester, const std::string& principal, Refusal kind,
              const std::string& why) {
    ++refused_total_;
    ++refused_[static_cast<int>(kind)];
    const bool first_of_kind =
        refusal_kinds_seen_.size() < 10000 &&
        refusal_kinds_seen_.insert({requester, static_cast<int>(kind) * 16 + static_cast<int>(r.action()) * 2 +
                                                   (r.program() == msg::AIRSPACE_SIM ? 1 : 0)})
            .second;
    if (refused_total_ <= kRefusalsLoggedInFull || first_of_kind) {
      log(fmt("refused %s %s for run %llu, key %u.%u from %s (%s; %ld refused so far): %s",
              r.action() == msg::START ? "a START" : r.action() == msg::SIGNAL ? "a SIGNAL" : "a RELEASE",
              r.program() == msg::AIRSPACE_SIM ? "of airspace_sim" : "of aircraft_agent",
              static_cast<unsigned long long>(r.run_id()), r.process_key(), r.incarnation(), principal.c_str(),
              refusal_name(kind), refused_total_, why.c_str()));
    }
    // Not answered on the topic when another requester's live process has
    // that key: the answer would share its keyed history (last 4) and could
    // push out its real news. Logged and counted all the same.
    for (const auto& [key, c] : children_) {
      if (key.second == r.process_key() && key.first != requester) return;
    }
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - last_refill_).count();
    last_refill_ = now;
    status_tokens_ = std::min(2 * kRefusalStatusesPerSecond, status_tokens_ + elapsed * kRefusalStatusesPerSecond);
    if (status_tokens_ >= 1.0) {
      status_tokens_ -= 1.0;
      publish(r, requester, msg::REFUSED, nullptr, why);
    }
  }

  void handle(const wire::Received<msg::LaunchRequest>& received) {
    const msg::LaunchRequest& r = received.data;
    if (r.host().to_string() != o_.host || r.launcher_incarnation() != incarnation_) return;  // not for this launcher
    const std::string requester = participant_name(received.writer.guidPrefix);
    const std::string principal = principal_of(requester, received.writer);
    auto it = children_.find({requester, r.process_key()});
    const bool same = it != children_.end() && it->second.start.run_id() == r.run_id() &&
                      it->second.start.incarnation() == r.incarnation();
    if (r.action() == msg::START) {
      // Each START once, started or refused: its writer delivers its history
      // again after a re-match (start_ledger.h), and a rogue may replay it.
      if (!handled_.first(requester, r.process_key(), r.run_id(), r.incarnation()) || same) return;
      start(r, received.writer, requester, principal, it);
      return;
    }
    if (r.action() != msg::SIGNAL && r.action() != msg::RELEASE) {
      refuse(r, requester, principal, Refusal::kBadField, "action " + std::to_string(r.action()) + " is no LaunchAction");
      return;
    }
    if (it == children_.end()) {
      // Another requester's process of that key is not this one's to touch.
      for (const auto& [key, c] : children_) {
        if (key.second == r.process_key()) {
          refuse(r, requester, principal, Refusal::kNotYours,
                 fmt("process %u here was started by another supervisor; a requester signals and releases only its own",
                     r.process_key()));
          return;
        }
      }
      return;  // it ended already
    }
    if (!same) return;  // news for an earlier run or incarnation of its own
    if (r.action() == msg::RELEASE) {
      end_child(it);
      return;
    }
    const std::optional<int> sig = signal_number(r.signal_kind());
    if (!sig) {
      refuse(r, requester, principal, Refusal::kBadField, "signal " + std::to_string(r.signal_kind()) + " is no LaunchSignal");
      return;
    }
    it->second.process->signal(*sig);
  }

  void start(const msg::LaunchRequest& r, const GUID_t& writer, const std::string& requester, const std::string& principal,
             std::map<ChildKey, Child>::iterator own) {
    // The command line from the typed request and this launcher's own
    // configuration; output files in the requester's run directory.
    config_.run_dir = run_dir_of(r.run_id(), requester);
    LaunchCommand command;
    if (const Verdict v = build_launch_command(r, config_, command); !v.accepted()) {
      refuse(r, requester, principal, v.refusal, v.reason);
      return;
    }
    if (own != children_.end()) end_child(own);  // its earlier run's or incarnation's process: superseded
    const long mine = std::count_if(children_.begin(), children_.end(), [&](const auto& c) { return c.second.principal == principal; });
    if (mine >= quota_) {
      refuse(r, requester, principal, Refusal::kOverQuota,
             fmt("%s runs %ld processes here: its quota (%d of this host's %d)", principal.c_str(), mine, quota_,
                 o_.capacity));
      return;
    }
    if (static_cast<int>(children_.size()) >= o_.capacity) {
      refuse(r, requester, principal, Refusal::kAtCapacity, fmt("at capacity (%d processes)", o_.capacity));
      return;
    }
    if (r.program() == msg::AIRCRAFT_AGENT) {
      try {
        minter_->use_for_agent(command.argv, {.aircraft = r.process_key(), .run_id = r.run_id(), .incarnation = r.incarnation()});
      } catch (const std::exception& e) {
        refuse(r, requester, principal, Refusal::kStartFailed, e.what());
        return;
      }
    }
    try {
      fs::create_directories(config_.run_dir);
      Child c{principal, writer, r,
              r.program() == msg::AIRCRAFT_AGENT && spawner_ ? spawner_->start(command.argv, command.log_file)
                                                             : std::make_unique<ChildProcess>(command.argv, command.log_file)};
      log(fmt("started %s for run %llu, key %u.%u (pid %d) for %s", r.program() == msg::AIRSPACE_SIM ? "airspace_sim" : "aircraft_agent",
              static_cast<unsigned long long>(r.run_id()), r.process_key(), r.incarnation(), c.process->pid(),
              principal.c_str()));
      auto [it, ok] = children_.insert_or_assign({requester, r.process_key()}, std::move(c));
      remember_run(r.run_id(), requester);
      publish(r, requester, msg::STARTED, &it->second, "");
    } catch (const std::exception& e) {
      refuse(r, requester, principal, Refusal::kStartFailed, e.what());
    }
  }

  /// LOG_DIR/run_R for the first requester that starts a process of run R
  /// here, LOG_DIR/run_R.HASH (of the requester) for any other: nobody
  /// writes into another's files, and nobody keeps another out of a run by
  /// naming its run id first.
  fs::path run_dir_of(std::uint64_t run_id, const std::string& requester) const {
    const fs::path dir = fs::path(o_.log_dir) / fmt("run_%llu", static_cast<unsigned long long>(run_id));
    const auto it = runs_.find(run_id);
    if (it == runs_.end() || it->second.first == requester) return dir;
    std::uint32_t h = 2166136261u;  // FNV-1a: a short, stable name
    for (const char c : requester) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
    return dir.string() + fmt(".%08x", h);
  }

  void remember_run(std::uint64_t run_id, const std::string& requester) {
    runs_.try_emplace(run_id, requester, 0).first->second.second = ++run_use_;  // the first requester stays
    if (runs_.size() <= kRunsRemembered) return;
    auto oldest = std::min_element(runs_.begin(), runs_.end(),
                                   [](const auto& a, const auto& b) { return a.second.second < b.second.second; });
    runs_.erase(oldest);
  }

  /// Stops the processes of each requester whose request writer has been
  /// gone from discovery (removed, or its participant's lease expired) for
  /// the orphan grace; returns when the next one is due. (Fast DDS 2.9's
  /// DataReader::get_matched_publications is "not supported yet": it
  /// returns no writer, which once stopped every process after the grace.)
  std::optional<Clock::time_point> stop_orphans(Clock::duration grace) {
    const auto now = Clock::now();
    std::optional<Clock::time_point> next;
    std::set<std::string> with_children;
    for (const auto& [key, c] : children_) {
      with_children.insert(key.first);
      if (node_->writer_partitions(c.writer)) {  // still discovered
        gone_since_.erase(key.first);
        continue;
      }
      const auto [entry, fresh] = gone_since_.try_emplace(key.first, now);
      const auto since = entry->second;
      if (fresh) log(fmt("%s out of reach; its processes keep running for %g s", c.principal.c_str(), o_.orphan_grace_s));
      if (now - since > grace) {
        const std::string gone = key.first;  // copies: the loop below erases `key` and `c`
        log(fmt("%s gone for %g s: stopping its processes", c.principal.c_str(), o_.orphan_grace_s));
        for (auto it = children_.begin(); it != children_.end();) {
          if ((it++)->first.first == gone) end_child(std::prev(it));
        }
        gone_since_.erase(gone);
        return now;  // the map changed: look again at once
      }
      const auto due = since + grace + std::chrono::milliseconds(1);
      if (!next || due < *next) next = due;
    }
    for (auto it = gone_since_.begin(); it != gone_since_.end();) {
      it = with_children.count(it->first) ? std::next(it) : gone_since_.erase(it);
    }
    return next;
  }

  void end_child(std::map<ChildKey, Child>::iterator it) {
    it->second.process->stop();
    publish(it->second.start, it->first.first, msg::ENDED, &it->second, "");
    children_.erase(it);
  }

  void reap() {
    if (spawner_) spawner_->check();  // a dead spawner is said when seen, and restarted
    for (auto it = children_.begin(); it != children_.end();) {
      if (it->second.process->poll()) {
        publish(it->second.start, it->first.first, msg::ENDED, &it->second, "");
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
  const int quota_;
  LauncherConfig config_;
  std::unique_ptr<wire::AgentMinter> minter_;  // off without a keystore (or a minting CA)
  std::unique_ptr<SpawnerClient> spawner_;     // null with --agent-binary: agents are exec'd
  wire::Node* node_ = nullptr;
  std::uint64_t incarnation_ = 0;
  std::uint64_t announce_seq_ = 0;
  wire::Writer<msg::HostAnnounce> announce_;
  wire::Writer<msg::LaunchStatus> status_;
  wire::Reader<msg::LaunchRequest> requests_;
  std::map<ChildKey, Child> children_;
  StartLedger handled_;  // every START handled here, so none is handled twice
  std::map<std::uint64_t, std::pair<std::string, std::uint64_t>> runs_;  // run id -> first requester, last use
  std::uint64_t run_use_ = 0;
  std::map<std::string, Clock::time_point> gone_since_;  // requesters whose writer is no longer matched
  // Refusals.
  long refused_total_ = 0;
  long refused_logged_total_ = 0;
  long failed_logged_ = 0;  // failed authentications last logged
  std::array<long, kRefusalKinds> refused_{};
  std::set<std::pair<std::string, int>> refusal_kinds_seen_;  // (requester, kind x action x program) already logged
  double status_tokens_ = 2 * kRefusalStatusesPerSecond;
  Clock::time_point last_refill_ = Clock::now();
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
