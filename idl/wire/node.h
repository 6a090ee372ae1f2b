#pragma once
/// @file
/// One process's DDS participant and the runtime's topics. The participant
/// comes from the profile "atc_participant" of the loaded QoS file, every
/// writer and reader from its topic's profile (topics.h), so one file states
/// the whole communication contract. Entities are deleted in reverse order
/// of creation when the node is destroyed.
///
///   Node node({.domain_id = domain, .qos_profile = qos_path, .name = "airspace_sim"});
///   auto states = node.writer<msg::AircraftState>();
///   auto advisories = node.reader<msg::SpeedAdvisory>();
///   Waiter waiter;  waiter.attach(advisories);  waiter.wait(timeout);

#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "idl/wire/peer_log.h"
#include "idl/wire/port_claim.h"
#include "idl/wire/qos_profile.h"
#include "idl/wire/security.h"
#include "idl/wire/topics.h"

namespace atc::wire {

namespace dds = eprosima::fastdds::dds;

/// With the wide port mapping (500 ports a domain, port_mapping.h) the RTPS
/// ports of domain 115 are the last below 65536.
inline constexpr int kMaxDomainId = 115;
/// Participant ids at most (the vast mapping's 0..619, domains 0..45; the
/// standard one, the default, has 0..119: participants_per_host()).
inline constexpr int kParticipantsPerDomain = 620;

/// Participant ids. The one-host profile announces only to the ports of ids
/// 0 and 1 (deploy/qos): the two processes every other one talks to. Any
/// other process takes a free id from kFirstOtherParticipantId up
/// (NodeOptions::id_search_start), so agents never announce to one another;
/// "free" means its ports are unbound and unclaimed (port_claim.h: two of
/// this project's processes never create a participant on one id at once).
inline constexpr int kSupervisorParticipantId = 0;
inline constexpr int kSimParticipantId = 1;
inline constexpr int kFirstOtherParticipantId = 2;

/// NodeOptions::answer_new_peers_after of the processes others join.
inline constexpr std::chrono::microseconds kAnswerNewPeersAfter{2000};

struct NodeOptions {
  int domain_id = 0;        // 0..kMaxDomainId
  std::string qos_profile;  // path of the XML profile file
  std::string name;         // participant name, seen in discovery and logs
  int participant_id = -1;  // kSupervisorParticipantId, kSimParticipantId, or -1: a free id from 2
  /// Without a fixed id, where the search for a free id starts: any number,
  /// folded into 2..244, the search going up and then wrapping around to 2.
  /// Agents pass their aircraft id, so a new agent does not take the ports
  /// that one which just ended left, while its peers still hold the ended
  /// one's discovery data until its lease expires.
  std::uint32_t id_search_start = 0;
  /// Simple discovery on one host: announce to this participant id alone
  /// (agents: kSimParticipantId), not to every fixed id (discovery.h,
  /// announce_only_to). -1: the profile's list.
  int announce_only_to = -1;
  /// Optional change to the profile's participant QoS before creation (a
  /// test's rogue participant announces itself to every port of the domain).
  std::function<void(dds::DomainParticipantQos&)> adjust_participant = {};
  /// Told of peers dropped for their lease and found again (PeerLog).
  PeerLog::Sink on_peer_event = {};
  /// Hold the answer to a newly discovered participant this long. Fast DDS
  /// 2.9 sends a new participant's first announcement before it listens
  /// (RTPSParticipantImpl::enable announces, then registers its receivers),
  /// so a peer that answers at once can be answered into the void: the
  /// newcomer then learns of it only from the peer's next announcement and
  /// gets the peer's endpoints only when its discovery readers ask again,
  /// 70 ms later. The processes others join (airspace_sim, the supervisor)
  /// wait; a newcomer (an agent) does not.
  std::chrono::microseconds answer_new_peers_after{0};
  /// DDS-Security (security.h): checked before the participant is made.
  SecurityConfig security = {};
};

inline bool written_by(const eprosima::fastrtps::rtps::GUID_t& writer, std::uint32_t pid);

/// A received sample with the writer that sent it.
template <typename Msg>
struct Received {
  Msg data;
  eprosima::fastrtps::rtps::GUID_t writer;
};

template <typename Msg>
class Writer {
 public:
  explicit Writer(dds::DataWriter* w = nullptr) : writer_(w) {}
  /// Publishes `m`; throws WireError if Fast DDS refuses it.
  void write(const Msg& m) const {
    if (!writer_->write(const_cast<Msg*>(&m))) {
      throw WireError(std::string("write on ") + TopicTraits<Msg>::kName + " failed");
    }
  }
  /// Ends this writer's instance with the key of `key` (keyed topics): it
  /// writes no more of it, and no deadline is watched for it.
  void unregister(const Msg& key) const {
    writer_->unregister_instance(const_cast<Msg*>(&key), eprosima::fastrtps::rtps::c_InstanceHandle_Unknown);
  }
  /// Marks the instance with the key of `key` as gone from the world
  /// (keyed topics): readers, late joiners too, see it disposed.
  void dispose(const Msg& key) const {
    writer_->dispose(const_cast<Msg*>(&key), eprosima::fastrtps::rtps::c_InstanceHandle_Unknown);
  }
  dds::DataWriter* raw() const { return writer_; }

 private:
  dds::DataWriter* writer_;
};

template <typename Msg>
class Reader {
 public:
  explicit Reader(dds::DataReader* r = nullptr) : reader_(r) {}
  /// Appends every available sample with valid data to `out`; returns how many.
  std::size_t take(std::vector<Received<Msg>>& out) const {
    std::size_t n = 0;
    Msg m;
    dds::SampleInfo info;
    while (reader_->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      out.push_back({m, info.sample_identity.writer_guid()});
      ++n;
    }
    return n;
  }
  dds::DataReader* raw() const { return reader_; }

 private:
  dds::DataReader* reader_;
};

class Node final {
 public:
  /// Loads the profile file and creates the participant. Throws WireError
  /// naming what failed.
  explicit Node(const NodeOptions& options);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  /// A writer with its topic's profile, optionally adjusted in code before
  /// it is created (a deadline that depends on the run's time scale).
  /// `partitions`: its publisher's partitions (none: the default one).
  template <typename Msg>
  Writer<Msg> writer(const std::function<void(dds::DataWriterQos&)>& adjust = {},
                     const std::vector<std::string>& partitions = {}) {
    dds::DataWriterQos qos;
    if (publisher_for({})->get_datawriter_qos_from_profile(TopicTraits<Msg>::kWriterProfile, qos) != ReturnCode_t::RETCODE_OK) {
      throw WireError(std::string("no data_writer profile ") + TopicTraits<Msg>::kWriterProfile);
    }
    if (adjust) adjust(qos);
    dds::DataWriter* w = publisher_for(partitions)->create_datawriter(topic<Msg>(), qos);
    if (w == nullptr) throw WireError(std::string("cannot create the writer of ") + TopicTraits<Msg>::kName);
    writers_.push_back(w);
    return Writer<Msg>(w);
  }

  /// A reader with its topic's profile, optionally adjusted before creation.
  /// `partitions`: its subscriber's partitions (none: the default one).
  template <typename Msg>
  Reader<Msg> reader(const std::function<void(dds::DataReaderQos&)>& adjust = {},
                     const std::vector<std::string>& partitions = {}) {
    dds::DataReaderQos qos;
    if (subscriber_for({})->get_datareader_qos_from_profile(TopicTraits<Msg>::kReaderProfile, qos) != ReturnCode_t::RETCODE_OK) {
      throw WireError(std::string("no data_reader profile ") + TopicTraits<Msg>::kReaderProfile);
    }
    if (adjust) adjust(qos);
    dds::DataReader* r = subscriber_for(partitions)->create_datareader(topic<Msg>(), qos);
    if (r == nullptr) throw WireError(std::string("cannot create the reader of ") + TopicTraits<Msg>::kName);
    readers_.push_back(r);
    return Reader<Msg>(r);
  }

  dds::DomainParticipant& participant() { return *participant_; }
  /// Peers dropped and found again so far.
  long peers_dropped() const { return peer_log_->dropped(); }
  long peers_found_again() const { return peer_log_->found_again(); }
  /// New participants discovered so far, and those whose answer was held
  /// (NodeOptions::answer_new_peers_after; bounded, peer_log.h).
  long peers_discovered() const { return peer_log_->discovered(); }
  long answers_held() const { return peer_log_->answers_held(); }
  /// Whether a sample's writer belongs to process `pid` (0: any), as far as
  /// this node can tell. With DDS-Security a GUID prefix is derived from the
  /// certificate and holds no pid; access control has checked the writer's
  /// role instead (only airspace_sim writes sweeps), so every writer passes.
  bool written_by(const eprosima::fastrtps::rtps::GUID_t& writer, std::uint32_t pid) const {
    return options_.security.enabled() || wire::written_by(writer, pid);
  }
  /// The partitions of a remote writer as discovered (PeerLog).
  std::optional<std::vector<std::string>> writer_partitions(const eprosima::fastrtps::rtps::GUID_t& writer) const {
    return peer_log_->writer_partitions(writer);
  }
  /// DDS-Security: a discovered participant's certificate subject (PeerLog).
  std::optional<std::string> participant_subject(const eprosima::fastrtps::rtps::GuidPrefix_t& participant) const {
    return peer_log_->participant_subject(participant);
  }
  /// DDS-Security: failed authentications so far, and of how many distinct participants.
  long peers_unauthenticated() const { return peer_log_->unauthenticated(); }
  long peers_unauthenticated_distinct() const { return peer_log_->unauthenticated_participants(); }
  /// How far discovery got with the peers named `name` (PeerLog::state_of).
  PeerState peer_state(const std::string& name) const { return peer_log_->state_of(name); }
  const NodeOptions& options() const { return options_; }

 private:
  template <typename Msg>
  dds::Topic* topic() {
    auto it = topics_.find(TopicTraits<Msg>::kName);
    if (it != topics_.end()) return it->second;
    dds::TypeSupport type(new typename TopicTraits<Msg>::PubSubType());
    // The IDL is compiled without type objects, so Fast DDS would only look
    // them up, and building its type-object registry for that cost a new
    // agent ~116 page faults. Endpoints match by type name.
    type->auto_fill_type_object(false);
    type->auto_fill_type_information(false);
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw WireError(std::string("cannot register the type of ") + TopicTraits<Msg>::kName);
    }
    dds::Topic* t = participant_->create_topic(TopicTraits<Msg>::kName, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    if (t == nullptr) throw WireError(std::string("cannot create topic ") + TopicTraits<Msg>::kName);
    topics_.emplace(TopicTraits<Msg>::kName, t);
    return t;
  }

  /// The publisher (subscriber) of a partition list, made on first use.
  dds::Publisher* publisher_for(const std::vector<std::string>& partitions);
  dds::Subscriber* subscriber_for(const std::vector<std::string>& partitions);

  NodeOptions options_;
  std::unique_ptr<PeerLog> peer_log_;  // outlives the participant
  std::optional<PortClaim> port_claim_;  // a free id's ports, held while the participant lives (port_claim.h)
  dds::DomainParticipant* participant_ = nullptr;
  std::map<std::vector<std::string>, dds::Publisher*> publishers_;
  std::map<std::vector<std::string>, dds::Subscriber*> subscribers_;
  std::map<std::string, dds::Topic*> topics_;
  std::vector<dds::DataWriter*> writers_;
  std::vector<dds::DataReader*> readers_;
};

/// Blocks until data arrives on any attached reader, the timeout passes, or
/// wake() is called (from a signal-watching thread or another thread).
class Waiter final {
 public:
  Waiter();
  ~Waiter();
  Waiter(const Waiter&) = delete;
  Waiter& operator=(const Waiter&) = delete;

  template <typename Msg>
  void attach(const Reader<Msg>& r) {
    attach_reader(r.raw());
  }
  /// True if data (or a wake) arrived before the timeout.
  bool wait(std::chrono::microseconds timeout);
  /// Makes the current or next wait() return at once.
  void wake();

 private:
  void attach_reader(dds::DataReader* r);
  dds::WaitSet waitset_;
  dds::GuardCondition guard_;
  std::vector<dds::DataReader*> readers_;
};

/// Ends a short-lived process (agent, simulator) after its writers were
/// flushed, without deleting its participant. Deleting it sends a goodbye
/// that makes peers remove the participant on their receive thread, which in
/// Fast DDS 2.9 races with their lease-check timer and can fail the
/// assertion `GUID_t::unknown() != remote_participant->m_guid` in
/// PDP::check_remote_participant_liveliness (seen in about 1 run in 5 with
/// 30 agents). Deleting only the writers is no better: a peer's receive
/// thread then unmatches each one holding the PDP lock while it waits for
/// the timer thread, which waits for that lock in a lease check (a deadlock
/// seen in the supervisor within 20 s of a soak, gdb). Without the goodbye,
/// peers drop it when its lease (10 s) expires, on the timer thread alone.
/// The cost: each reader that had matched one of its writers keeps a record
/// of that writer for ever (Fast DDS 2.9 frees it only when a writer leaves
/// without a lease drop), so a long-lived process should not read topics
/// that short-lived ones write. stdio is flushed; the kernel closes the
/// sockets.
[[noreturn]] void exit_without_goodbye(int code);

/// Ends the process at once, stdio flushed, without static destructors: for
/// a process whose participants are deleted by now. Fast DDS 2.9's
/// DomainParticipantFactory destructor sleeps 100 ms at exit, which every
/// supervisor run paid on top of its work.
[[noreturn]] void exit_now(int code);

/// The low 16 bits of the process id that Fast DDS 2.9 writes into bytes 4-5
/// of a participant's GUID prefix (bytes 6-7 are random). Without
/// DDS-Security this binds a writer to a process as a consistency check, not
/// as authentication.
std::uint16_t guid_process_id16(const eprosima::fastrtps::rtps::GUID_t& guid);

/// Whether a sample's writer belongs to process `pid` (0 accepts any writer).
inline bool written_by(const eprosima::fastrtps::rtps::GUID_t& writer, std::uint32_t pid) {
  return pid == 0 || guid_process_id16(writer) == static_cast<std::uint16_t>(pid & 0xFFFFu);
}

}  // namespace atc::wire
