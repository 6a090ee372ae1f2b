#pragma once
/// @file
/// The supervisor's side of the host launchers: hears their announcements
/// (HostDirectory), asks them to start, signal and release processes
/// (atc/launch_request) and follows what became of each (atc/launch_status).
/// A RemoteProcess is one such process behind the ManagedProcess interface,
/// so the supervision loop treats local and remote processes alike.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "idl/wire/node.h"
#include "idl/wire/reader_events.h"
#include "supervisor/lan/host_directory.h"
#include "supervisor/lan/launch_args.h"
#include "supervisor/process/event_loop.h"
#include "supervisor/process/managed_process.h"

namespace atc {

class RemoteProcess;

/// The typed parameters of a remote START (idl/launch_request.idl); the
/// launcher builds the command line from them (launch_args.h).
struct RemoteParameters {
  msg::LaunchRun run;
  msg::LaunchSimulator simulator;  // AIRSPACE_SIM
  msg::LaunchAgent agent;          // AIRCRAFT_AGENT (its aircraft is the process key)
};

struct RemoteStart {
  std::string host;
  std::uint64_t run_id = 0;
  std::uint32_t process_key = 0;
  std::uint32_t incarnation = 0;
  msg::LaunchProgram program = msg::AIRCRAFT_AGENT;
  RemoteParameters parameters;
};

/// A participant as launchers and supervisors name it (LaunchStatus::requester):
/// its GUID prefix in hex.
std::string participant_name(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix);

class LaunchClient final {
 public:
  using Clock = std::chrono::steady_clock;
  /// Its readers wake `loop` through `events`; its waits run `loop`.
  LaunchClient(wire::Node& node, std::chrono::milliseconds host_timeout, EventLoop& loop, wire::ReaderEvents& events);

  /// Takes announcements and statuses, expires silent hosts (what ran there
  /// is ended with a note). Returns the hosts lost by this call.
  std::vector<std::string> pump();
  /// Pumps until `n` hosts are alive; false on timeout or stop.
  bool wait_for_hosts(int n, std::chrono::milliseconds timeout);

  HostDirectory& hosts() { return hosts_; }
  /// Launch statuses from processes other than the host's launcher.
  long foreign() const { return foreign_; }


  /// Asks `s.host` to start a process; throws std::invalid_argument if the
  /// host is unknown or lost, or a name does not fit the wire's bounds.
  std::unique_ptr<ManagedProcess> start(const RemoteStart& s);

 private:
  friend class RemoteProcess;  // its state lives here, updated by pump()
  struct Tracked {
    RemoteStart start;
    std::uint64_t launcher_incarnation = 0;
    pid_t pid = 0;
    std::optional<ExitStatus> status;
  };
  using Key = std::tuple<std::string, std::uint32_t, std::uint64_t, std::uint32_t>;  // host, process, run, incarnation

  void request(const Tracked& t, msg::LaunchAction action, msg::LaunchSignal sig);
  void release(const Key& key);
  /// Ends, with `why`, every process of `host` not yet ended.
  void end_on_host(const std::string& host, const std::string& why);

  /// Whether an announcement of `host` comes from its launcher: with
  /// DDS-Security, from a writer in the partition only launcher_HOST is
  /// granted (security.h); plain, from the process it names.
  bool announced_by_launcher_of(const std::string& host, const eprosima::fastrtps::rtps::GUID_t& writer, std::uint32_t pid);
  /// Whether a status of `host` comes from its launcher: secure, from the
  /// participant whose announcement was accepted; plain, from its process.
  bool from_launcher_of(const std::string& host, const eprosima::fastrtps::rtps::GUID_t& writer, std::uint32_t pid) const;

  wire::Node& node_;
  std::string self_;  // participant_name of this supervisor's participant
  std::map<std::string, eprosima::fastrtps::rtps::GuidPrefix_t> launcher_participants_;  // secure: by host
  HostDirectory hosts_;
  EventLoop& loop_;
  wire::Writer<msg::LaunchRequest> requests_;
  wire::Reader<msg::LaunchStatus> statuses_;
  wire::Reader<msg::HostAnnounce> announces_;
  std::map<Key, Tracked> tracked_;
  long foreign_ = 0;
  /// Requests refused by each host's launcher, from anyone (its statuses'
  /// count), and when that was last logged.
  std::map<std::string, std::pair<std::uint64_t, Clock::time_point>> refused_by_host_;
};

}  // namespace atc
