#include "supervisor/lan/launch_client.h"

#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "airspace_sim/util/log.h"

namespace atc {

/// A process started by a host launcher. Its state is what the launcher
/// reported; if the host is lost, it is ended with a note.
class RemoteProcess final : public ManagedProcess {
 public:
  RemoteProcess(LaunchClient& client, LaunchClient::Key key) : client_(client), key_(std::move(key)) {}
  ~RemoteProcess() override {
    if (running()) stop();
    client_.release(key_);
  }

  pid_t pid() const override { return tracked().pid; }
  std::string host() const override { return std::get<0>(key_); }
  const std::optional<ExitStatus>& status() const override { return tracked().status; }
  bool poll() override {
    client_.pump();
    return !running();
  }
  void signal(int sig) const override {
    const std::optional<msg::LaunchSignal> kind = signal_kind(sig);
    if (!kind) throw std::invalid_argument("signal " + std::to_string(sig) + " is not one a launcher sends (launch_request.idl)");
    if (running()) client_.request(tracked(), msg::SIGNAL, *kind);
  }
  void stop(std::chrono::milliseconds grace = std::chrono::milliseconds(2000)) override {
    for (int sig : {SIGTERM, SIGKILL}) {
      if (!running()) return;
      signal(sig);
      const auto until = LaunchClient::Clock::now() + (sig == SIGTERM ? grace : std::chrono::milliseconds(3000));
      // The launcher's ENDED status wakes the loop.
      client_.loop_.wait_until([&] {
        client_.pump();
        return !running();
      }, until);
    }
    if (running()) {
      client_.tracked_.at(key_).status = ExitStatus{0, SIGKILL, 0, 0.0, "no answer from host " + host() + " to SIGKILL"};
      client_.hosts_.placed(host(), -1);
    }
  }

 private:
  const LaunchClient::Tracked& tracked() const { return client_.tracked_.at(key_); }
  LaunchClient& client_;
  LaunchClient::Key key_;
};

std::string participant_name(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  std::string s;
  for (const auto b : prefix.value) {
    char hex[3];
    std::snprintf(hex, sizeof hex, "%02x", static_cast<unsigned>(b));
    s += hex;
  }
  return s;
}

LaunchClient::LaunchClient(wire::Node& node, std::chrono::milliseconds host_timeout, EventLoop& loop,
                           wire::ReaderEvents& events)
    : node_(node),
      self_(participant_name(node.participant().guid().guidPrefix)),
      hosts_(host_timeout),
      loop_(loop),
      requests_(node.writer<msg::LaunchRequest>()),
      statuses_(node.reader<msg::LaunchStatus>({}, {wire::kAllHostPartitions})),
      announces_(node.reader<msg::HostAnnounce>({}, {wire::kAllHostPartitions})) {
  events.watch_data(statuses_.raw());
  events.watch_data(announces_.raw());
}

bool LaunchClient::announced_by_launcher_of(const std::string& host, const eprosima::fastrtps::rtps::GUID_t& writer,
                                           std::uint32_t pid) {
  if (!node_.options().security.enabled()) return wire::written_by(writer, pid);
  // Its partition host_HOST, which access control granted only to launcher_HOST;
  // its participant then speaks for the host (statuses).
  const auto partitions = node_.writer_partitions(writer);
  if (!partitions || wire::host_of_partitions(*partitions) != host) return false;
  launcher_participants_[host] = writer.guidPrefix;
  return true;
}

bool LaunchClient::from_launcher_of(const std::string& host, const eprosima::fastrtps::rtps::GUID_t& writer,
                                    std::uint32_t pid) const {
  if (!node_.options().security.enabled()) return wire::written_by(writer, pid);
  const auto it = launcher_participants_.find(host);
  return it != launcher_participants_.end() && it->second == writer.guidPrefix;
}

std::vector<std::string> LaunchClient::pump() {
  const auto now = Clock::now();
  std::vector<wire::Received<msg::HostAnnounce>> announces;
  announces_.take(announces);
  for (const auto& a : announces) {
    const std::string host = a.data.host().to_string();
    if (!announced_by_launcher_of(host, a.writer, a.data.launcher_pid())) {
      ++foreign_;
      continue;
    }
    if (hosts_.heard(host, a.data.launcher_pid(), a.data.launcher_incarnation(), a.data.capacity(), a.data.running(), now,
                     a.data.quota())) {
      // Its children died with the old launcher, and the new one ignores
      // requests for the old one: no status will ever come for them.
      end_on_host(host, "the launcher of host " + host + " restarted");
    }
  }
  std::vector<wire::Received<msg::LaunchStatus>> statuses;
  statuses_.take(statuses);
  for (const auto& s : statuses) {
    const std::string host = s.data.host().to_string();
    const HostInfo* h = hosts_.find(host);
    if (h == nullptr || !from_launcher_of(host, s.writer, h->launcher_pid)) {
      ++foreign_;
      continue;
    }
    // A host that refuses requests (anyone's) is told to the operator, every 10 s at most.
    auto& [refused, logged_at] = refused_by_host_[host];
    if (s.data.refused_total() > refused && now - logged_at > std::chrono::seconds(10)) {
      logged_at = now;
      log_line("supervisor", "host " + host + " has refused " + std::to_string(s.data.refused_total()) +
                                 " launch requests so far (its log says whose and why)");
    }
    refused = std::max<std::uint64_t>(refused, s.data.refused_total());
    // Another requester's news (a refusal of someone's request for a key
    // this supervisor uses too) is not about its process.
    if (s.data.requester().to_string() != self_) continue;
    auto it = tracked_.find(Key{host, s.data.process_key(), s.data.run_id(), s.data.incarnation()});
    if (it == tracked_.end() || it->second.status) continue;  // an earlier run's or incarnation's news
    Tracked& t = it->second;
    if (s.data.state() == msg::STARTED) {
      t.pid = static_cast<pid_t>(s.data.pid());
    } else if (s.data.state() == msg::ENDED) {
      t.status = ExitStatus{static_cast<int>(s.data.exit_code()), static_cast<int>(s.data.exit_signal()),
                            static_cast<long>(s.data.max_rss_kb()), s.data.cpu_ms(), {}};
      hosts_.placed(t.start.host, -1);
    } else {
      t.status = ExitStatus{127, 0, 0, 0.0, "refused by host " + t.start.host + ": " + s.data.reason().to_string()};
      hosts_.placed(t.start.host, -1);
    }
  }
  const std::vector<std::string> lost = hosts_.expire(now);
  for (const std::string& host : lost) end_on_host(host, "host " + host + " lost (no announcement)");
  return lost;
}

void LaunchClient::end_on_host(const std::string& host, const std::string& why) {
  for (auto& [key, t] : tracked_) {
    if (std::get<0>(key) == host && !t.status) t.status = ExitStatus{0, SIGKILL, 0, 0.0, why};
  }
}

bool LaunchClient::wait_for_hosts(int n, std::chrono::milliseconds timeout) {
  return loop_.wait_until([&] {
    pump();
    return static_cast<int>(hosts_.alive().size()) >= n;
  }, Clock::now() + timeout);
}

std::unique_ptr<ManagedProcess> LaunchClient::start(const RemoteStart& s) {
  const HostInfo* h = hosts_.find(s.host);
  if (h == nullptr || h->lost) throw std::invalid_argument("host " + s.host + " is not available");
  const Key key{s.host, s.process_key, s.run_id, s.incarnation};
  Tracked& t = tracked_[key];
  t = Tracked{s, h->launcher_incarnation, 0, std::nullopt};
  hosts_.placed(s.host, +1);
  request(t, msg::START, msg::SIGNAL_TERM);
  return std::make_unique<RemoteProcess>(*this, key);
}

void LaunchClient::request(const Tracked& t, msg::LaunchAction action, msg::LaunchSignal sig) {
  msg::LaunchRequest r;
  r.host(t.start.host);
  r.process_key(t.start.process_key);
  r.run_id(t.start.run_id);
  r.incarnation(t.start.incarnation);
  r.launcher_incarnation(t.launcher_incarnation);
  r.program(t.start.program);
  r.action(action);
  r.signal_kind(sig);
  if (action == msg::START) {
    r.run(t.start.parameters.run);
    r.simulator(t.start.parameters.simulator);
    r.agent(t.start.parameters.agent);
  }
  requests_.write(r);
}

void LaunchClient::release(const Key& key) {
  auto it = tracked_.find(key);
  if (it == tracked_.end()) return;
  const HostInfo* h = hosts_.find(std::get<0>(key));
  if (h != nullptr && !h->lost) request(it->second, msg::RELEASE, msg::SIGNAL_TERM);
  tracked_.erase(it);
}

}  // namespace atc
