#include "idl/wire/node.h"
#include "idl/wire/agent_minting.h"
#include "idl/wire/discovery.h"
#include "idl/wire/port_mapping.h"

#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <arpa/inet.h>
#include <dirent.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>

namespace atc::wire {
namespace {

bool udp_port_free(std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return true;  // cannot tell; Fast DDS will say
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_ANY);  // busy if bound on any address
  a.sin_port = htons(port);
  const bool free = ::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
  ::close(fd);
  return free;
}

/// The unicast ports of participant `id`: metatraffic, then user traffic.
std::array<std::uint16_t, 2> unicast_ports(const eprosima::fastrtps::rtps::PortParameters& p, int domain, int id) {
  const std::uint32_t metatraffic = p.getUnicastPort(static_cast<std::uint32_t>(domain), static_cast<std::uint32_t>(id));
  return {static_cast<std::uint16_t>(metatraffic), static_cast<std::uint16_t>(metatraffic - p.offsetd1 + p.offsetd3)};
}

bool ports_free(const std::array<std::uint16_t, 2>& ports) { return udp_port_free(ports[0]) && udp_port_free(ports[1]); }

/// Whether this process has a UDP socket bound to `port`. Fast DDS creates a
/// participant even when it could not bind its unicast ports, and such a
/// participant is never found or never receives data; this tells.
bool own_socket_on(std::uint16_t port) {
  DIR* dir = ::opendir("/proc/self/fd");
  if (dir == nullptr) return true;  // cannot tell
  bool found = false;
  while (const dirent* e = ::readdir(dir)) {
    sockaddr_in a{};
    socklen_t len = sizeof a;
    const int fd = std::atoi(e->d_name);
    if (fd > 2 && ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0 && a.sin_family == AF_INET &&
        ntohs(a.sin_port) == port) {
      found = true;
      break;
    }
  }
  ::closedir(dir);
  return found;
}

}  // namespace

Node::Node(const NodeOptions& options) : options_(options) {
  if (options.domain_id < 0 || options.domain_id > kMaxDomainId) {
    throw WireError("domain id must be in [0, " + std::to_string(kMaxDomainId) + "], got " +
                    std::to_string(options.domain_id) + " (the wide port mapping gives every domain 500 ports, port_mapping.h)");
  }
  load_qos_profile(options.qos_profile);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile("atc_participant", qos) != ReturnCode_t::RETCODE_OK) {
    throw WireError("QoS profile " + options.qos_profile + ": no participant profile 'atc_participant'");
  }
  qos.name(options.name);
  auto& wire = qos.wire_protocol();
  // The id is chosen here, not by Fast DDS's mutation_tries: a fixed id
  // must not move (peers look for it there), and a search from the hint,
  // not from 2, keeps a new agent off the ports an agent left a moment ago.
  wire.builtin.mutation_tries = 0;
  const PortMapping ports_mapping = current_port_mapping();  // port_mapping.h: standard unless a run needs more
  apply_port_mapping(ports_mapping, options.domain_id, qos);  // throws if the domain's ports would pass 65535
  apply_discovery(options.domain_id, options.participant_id, qos);  // discovery.h: simple, or the supervisor's hub
  if (options.announce_only_to >= 0) announce_only_to(options.domain_id, options.announce_only_to, qos);
  check_identity(options.security);  // a wrong file would fail creation without a word
  apply_security(options.security, qos);
  if (options.adjust_participant) options.adjust_participant(qos);
  peer_log_ = std::make_unique<PeerLog>(options.on_peer_event, options.answer_new_peers_after);
  // Creates the participant on `id`; false if another process bound its ports first.
  // Both ports are checked: two processes starting on one id at once can
  // each win one of them, and the one left with the metatraffic port alone
  // discovers its peers but never receives a sample (seen: an agent matched
  // with the simulator's sweep writer that got no sweep in 30 s).
  const auto create = [&](int id) {
    wire.participant_id = id;
    // No status through the listener: readers' data is waited for in Waiter.
    participant_ = factory->create_participant(options.domain_id, qos, peer_log_.get(), dds::StatusMask::none());
    const auto ports = unicast_ports(wire.port, options.domain_id, id);
    if (participant_ != nullptr && !(own_socket_on(ports[0]) && own_socket_on(ports[1]))) {
      factory->delete_participant(participant_);
      participant_ = nullptr;
      return false;
    }
    return true;
  };
  if (options.participant_id >= 0) {
    const auto ports = unicast_ports(wire.port, options.domain_id, options.participant_id);
    if (!ports_free(ports) || !create(options.participant_id)) {
      throw WireError("domain " + std::to_string(options.domain_id) + " is in use on this host (UDP port " +
                      std::to_string(ports[0]) + " or " + std::to_string(ports[1]) + " of participant " +
                      std::to_string(options.participant_id) +
                      " is taken): is another run using it? choose another --domain");
    }
  } else {
    // The first id from the hint whose ports are free, wrapping around inside
    // 2..119 (standard ports) or 2..244 (wide).
    const int others = participants_per_host(ports_mapping) - kFirstOtherParticipantId;
    for (int k = 0; k < others; ++k) {
      const int id = kFirstOtherParticipantId + static_cast<int>((options.id_search_start + static_cast<std::uint32_t>(k)) % static_cast<std::uint32_t>(others));
      const auto ports = unicast_ports(wire.port, options.domain_id, id);
      // Claimed first (port_claim.h), so no other process of the project
      // creates a participant on this id while this one does.
      auto claim = PortClaim::try_claim(ports);
      if (!claim || !ports_free(ports)) continue;
      port_claim_ = std::move(claim);
      if (create(id)) break;  // made, or failed otherwise
      port_claim_.reset();
    }
  }
  if (participant_ == nullptr) {
    throw WireError("cannot create a DDS participant on domain " + std::to_string(options.domain_id) +
                    " with profile " + options.qos_profile +
                    (options.participant_id >= 0 ? std::string()
                                                 : " (free ports were looked for among participant ids " +
                                                       std::to_string(kFirstOtherParticipantId) + ".." +
                                                       std::to_string(participants_per_host(ports_mapping) - 1) + ")"));
  }
  release_minted_key(options.security);  // agent_minting.h: Fast DDS has read it; a minted key leaves the disk now
  publisher_for({});
  subscriber_for({});
}

dds::Publisher* Node::publisher_for(const std::vector<std::string>& partitions) {
  if (auto it = publishers_.find(partitions); it != publishers_.end()) return it->second;
  dds::PublisherQos qos = dds::PUBLISHER_QOS_DEFAULT;
  for (const auto& p : partitions) qos.partition().push_back(p.c_str());
  dds::Publisher* pub = participant_->create_publisher(qos);
  if (pub == nullptr) throw WireError("cannot create a publisher (partitions: " + std::to_string(partitions.size()) + ")");
  return publishers_.emplace(partitions, pub).first->second;
}

dds::Subscriber* Node::subscriber_for(const std::vector<std::string>& partitions) {
  if (auto it = subscribers_.find(partitions); it != subscribers_.end()) return it->second;
  dds::SubscriberQos qos = dds::SUBSCRIBER_QOS_DEFAULT;
  for (const auto& p : partitions) qos.partition().push_back(p.c_str());
  dds::Subscriber* sub = participant_->create_subscriber(qos);
  if (sub == nullptr) throw WireError("cannot create a subscriber (partitions: " + std::to_string(partitions.size()) + ")");
  return subscribers_.emplace(partitions, sub).first->second;
}

Node::~Node() {
  // Reverse order of creation: endpoints, then topics, then the participant.
  // (Fast DDS 2.9 hands out an entity's own publisher/subscriber as const only.)
  for (auto it = readers_.rbegin(); it != readers_.rend(); ++it) {
    const_cast<dds::Subscriber*>((*it)->get_subscriber())->delete_datareader(*it);
  }
  for (auto it = writers_.rbegin(); it != writers_.rend(); ++it) {
    const_cast<dds::Publisher*>((*it)->get_publisher())->delete_datawriter(*it);
  }
  for (auto& [partitions, sub] : subscribers_) participant_->delete_subscriber(sub);
  for (auto& [partitions, pub] : publishers_) participant_->delete_publisher(pub);
  for (auto& [name, topic] : topics_) participant_->delete_topic(topic);
  if (participant_) dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

Waiter::Waiter() { waitset_.attach_condition(guard_); }

Waiter::~Waiter() {
  for (dds::DataReader* r : readers_) waitset_.detach_condition(r->get_statuscondition());
  waitset_.detach_condition(guard_);
}

void Waiter::attach_reader(dds::DataReader* r) {
  dds::StatusCondition& c = r->get_statuscondition();
  c.set_enabled_statuses(dds::StatusMask::data_available());
  waitset_.attach_condition(c);
  readers_.push_back(r);
}

bool Waiter::wait(std::chrono::microseconds timeout) {
  dds::ConditionSeq active;
  const auto us = timeout.count();
  const eprosima::fastrtps::Duration_t t(static_cast<std::int32_t>(us / 1000000),
                                         static_cast<std::uint32_t>((us % 1000000) * 1000));
  const bool woke = waitset_.wait(active, t) == ReturnCode_t::RETCODE_OK;
  if (guard_.get_trigger_value()) guard_.set_trigger_value(false);
  return woke;
}

void Waiter::wake() { guard_.set_trigger_value(true); }

void exit_without_goodbye(int code) { exit_now(code); }

void exit_now(int code) {
  std::fflush(nullptr);
  std::_Exit(code);
}

std::uint16_t guid_process_id16(const eprosima::fastrtps::rtps::GUID_t& guid) {
  const auto& v = guid.guidPrefix.value;
  return static_cast<std::uint16_t>(v[4] | (v[5] << 8));
}

}  // namespace atc::wire
