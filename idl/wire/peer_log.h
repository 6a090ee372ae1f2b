#pragma once
/// @file
/// The discovery events of a participant that matter to its process: a peer
/// dropped because nothing was heard from it for its lease, and one found
/// again after that. After a drop that the peer did not notice, Fast DDS 2.9
/// does not always match the peer's endpoints again: when 2 cores ran 100
/// agents that each read every aircraft's state sample, most agents dropped
/// this way recovered and some never answered again, which is why a process
/// wants to know. It also keeps the partitions of every remote writer
/// discovered: with DDS-Security, access control has checked them against
/// the writer's permissions, so an advisory writer's partition tells which
/// aircraft its participant may speak for (security.h).

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <map>
#include <optional>
#include <vector>

#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <mutex>
#include <set>
#include <string>

namespace atc::wire {

enum class PeerEvent { kDropped, kFoundAgain };

/// How far this participant got with the peers of one name, the most
/// advanced of them: what an agent that heard nothing from the simulator
/// says of it.
enum class PeerState { kNotDiscovered, kDiscovered, kAuthenticated };
const char* describe(PeerState s);

class PeerLog final : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  /// Called on a Fast DDS thread with the event and the peer's "name (pid P)".
  using Sink = std::function<void(PeerEvent event, const std::string& peer)>;
  /// `answer_delay`: how long a newly discovered participant's discovery
  /// is held before this participant answers it (Node::answer_new_peers_after).
  /// The holds are bounded: at most kHoldBurst in a row, refilled at
  /// kHoldShare of the time, so announcements from anyone (a forged one
  /// costs the sender a datagram) cannot keep Fast DDS's discovery thread
  /// asleep; past the bound new participants are answered at once.
  explicit PeerLog(Sink sink, std::chrono::microseconds answer_delay = {})
      : sink_(std::move(sink)), answer_delay_(answer_delay), hold_budget_(kHoldBurst) {}

  static constexpr std::chrono::microseconds kHoldBurst{100000};  // 50 holds of 2 ms: a wave of agents started ahead at 500
  static constexpr double kHoldShare = 0.1;                       // then at most 10% of the thread's time

  void on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override;
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* participant,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  /// DDS-Security: a remote participant whose authentication failed.
  void onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant* participant,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override;

  /// With DDS-Security, the certificate subject of a discovered participant
  /// (its identity token's dds.cert.sn; a participant is discovered only
  /// once authenticated); nullopt if unknown or plain DDS.
  std::optional<std::string> participant_subject(const eprosima::fastrtps::rtps::GuidPrefix_t& participant) const;
  /// The live peers named `name` (the participant name, e.g. "airspace_sim"):
  /// none discovered, discovered (with DDS-Security: its handshake not
  /// completed), or authenticated.
  PeerState state_of(const std::string& name) const;
  /// Failed authentications so far (Fast DDS retries a handshake every second or so).
  long unauthenticated() const { return unauthenticated_.load(); }
  /// Distinct remote participants whose authentication failed so far.
  long unauthenticated_participants() const;

  /// The partitions of the remote writer `writer` as discovered; nullopt if
  /// it is not (or no longer) known.
  std::optional<std::vector<std::string>> writer_partitions(const eprosima::fastrtps::rtps::GUID_t& writer) const;

  /// New participants whose answer was held (answer_delay), of all new
  /// participants discovered (authenticated or not: Fast DDS reports one
  /// before its handshake).
  long answers_held() const { return answers_held_.load(); }
  long discovered() const { return discovered_.load(); }
  long dropped() const { return dropped_.load(); }
  long found_again() const { return found_again_.load(); }

 private:
  Sink sink_;
  /// Whether this new participant's answer may be held (the bound above).
  bool take_hold();

  std::chrono::microseconds answer_delay_;
  std::chrono::duration<double, std::micro> hold_budget_;      // guarded by mutex_
  std::chrono::steady_clock::time_point hold_refilled_ = std::chrono::steady_clock::now();  // guarded by mutex_
  std::atomic<long> answers_held_{0};
  std::atomic<long> discovered_{0};
  std::atomic<long> dropped_{0};
  std::atomic<long> found_again_{0};
  std::atomic<long> unauthenticated_{0};
  mutable std::mutex mutex_;
  /// The peers dropped most recently, to tell one found again: at most
  /// kRememberedDrops, oldest forgotten first (a supervisor sees a new
  /// agent participant drop every few hundred milliseconds for hours; a
  /// peer comes back after a partition of seconds).
  static constexpr std::size_t kRememberedDrops = 1024;
  std::map<std::string, std::uint64_t> dropped_peers_;         // peer -> drop number; guarded by mutex_
  std::deque<std::pair<std::string, std::uint64_t>> drop_order_;  // oldest first; guarded by mutex_
  std::uint64_t drops_seen_ = 0;                               // guarded by mutex_
  std::map<eprosima::fastrtps::rtps::GUID_t, std::vector<std::string>> writer_partitions_;  // guarded by mutex_
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::string> subjects_;                   // guarded by mutex_
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> unauthenticated_peers_;                   // guarded by mutex_
  /// Live peers (discovered, not yet removed or dropped): a name each, and
  /// those authenticated (both erased when a peer is removed or dropped).
  std::map<eprosima::fastrtps::rtps::GuidPrefix_t, std::string> live_names_;                 // guarded by mutex_
  std::set<eprosima::fastrtps::rtps::GuidPrefix_t> authenticated_;                           // guarded by mutex_
};

/// A sink for the simulator and the supervisor: logs peers found again as
/// `component`. Drops are not logged: agents and simulators end without a
/// goodbye (exit_without_goodbye), so a drop is how they normally leave.
PeerLog::Sink log_peers_found_again(std::string component);

}  // namespace atc::wire
