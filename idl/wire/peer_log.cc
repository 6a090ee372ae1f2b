#include "idl/wire/peer_log.h"

#include <algorithm>
#include <thread>

#include "airspace_sim/util/log.h"
#include "idl/wire/node.h"

namespace atc::wire {

void PeerLog::on_participant_discovery(eprosima::fastdds::dds::DomainParticipant* /*participant*/,
                                       eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) {
  using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
  // The GUID prefix differs per participant; name and pid say who it was.
  const std::string peer = std::string(info.info.m_participantName.c_str()) + " (pid " +
                           std::to_string(guid_process_id16(info.info.m_guid)) + ")";
  if (info.status == Info::DISCOVERED_PARTICIPANT) {
    ++discovered_;
    // Fast DDS calls this before it answers the new participant (its DATA(p)
    // and the first discovery heartbeats go out after it returns).
    if (answer_delay_.count() > 0 && take_hold()) {
      ++answers_held_;
      std::this_thread::sleep_for(answer_delay_);
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    live_names_[info.info.m_guid.guidPrefix] = info.info.m_participantName.c_str();
    for (const auto& p : info.info.identity_token_.properties()) {
      if (p.name() == "dds.cert.sn") subjects_[info.info.m_guid.guidPrefix] = p.value();
    }
  } else if (info.status == Info::REMOVED_PARTICIPANT || info.status == Info::DROPPED_PARTICIPANT) {
    const std::lock_guard<std::mutex> lock(mutex_);
    subjects_.erase(info.info.m_guid.guidPrefix);
    live_names_.erase(info.info.m_guid.guidPrefix);
    authenticated_.erase(info.info.m_guid.guidPrefix);
  }
  if (info.status == Info::DROPPED_PARTICIPANT) {
    ++dropped_;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      dropped_peers_[peer] = ++drops_seen_;
      drop_order_.emplace_back(peer, drops_seen_);
      while (drop_order_.size() > kRememberedDrops) {
        // Forget the oldest drop unless the peer dropped again since.
        const auto& [old_peer, number] = drop_order_.front();
        if (auto it = dropped_peers_.find(old_peer); it != dropped_peers_.end() && it->second == number) dropped_peers_.erase(it);
        drop_order_.pop_front();
      }
    }
    if (sink_) sink_(PeerEvent::kDropped, peer);
  } else if (info.status == Info::DISCOVERED_PARTICIPANT) {
    bool again = false;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      again = dropped_peers_.erase(peer) > 0;
    }
    if (again) {
      ++found_again_;
      if (sink_) sink_(PeerEvent::kFoundAgain, peer);
    }
  }
}

bool PeerLog::take_hold() {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  hold_budget_ = std::min<std::chrono::duration<double, std::micro>>(kHoldBurst, hold_budget_ + kHoldShare * (now - hold_refilled_));
  hold_refilled_ = now;
  if (hold_budget_ < answer_delay_) return false;
  hold_budget_ -= answer_delay_;
  return true;
}

void PeerLog::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant* /*participant*/,
                                     eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) {
  using Info = eprosima::fastrtps::rtps::WriterDiscoveryInfo;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (info.status == Info::DISCOVERED_WRITER || info.status == Info::CHANGED_QOS_WRITER) {
    writer_partitions_[info.info.guid()] = info.info.m_qos.m_partition.names();
  } else {
    writer_partitions_.erase(info.info.guid());
  }
}

void PeerLog::onParticipantAuthentication(eprosima::fastdds::dds::DomainParticipant* /*participant*/,
                                          eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) {
  if (info.status == eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT) {
    const std::lock_guard<std::mutex> lock(mutex_);
    // Erased with the peer's removal; bounded like the failures below.
    if (authenticated_.size() < 100000) authenticated_.insert(info.guid.guidPrefix);
    return;
  }
  if (info.status != eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::UNAUTHORIZED_PARTICIPANT) return;
  ++unauthenticated_;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (unauthenticated_peers_.size() < 100000) unauthenticated_peers_.insert(info.guid.guidPrefix);  // bounded
}

PeerState PeerLog::state_of(const std::string& name) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  PeerState best = PeerState::kNotDiscovered;
  for (const auto& [prefix, peer] : live_names_) {
    if (peer != name) continue;
    if (authenticated_.contains(prefix)) return PeerState::kAuthenticated;
    best = PeerState::kDiscovered;
  }
  return best;
}

const char* describe(PeerState s) {
  static constexpr const char* kNames[] = {"not discovered", "discovered", "authenticated"};  // PeerState's order
  return kNames[static_cast<int>(s)];
}

long PeerLog::unauthenticated_participants() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<long>(unauthenticated_peers_.size());
}

std::optional<std::string> PeerLog::participant_subject(const eprosima::fastrtps::rtps::GuidPrefix_t& participant) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = subjects_.find(participant);
  if (it == subjects_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::vector<std::string>> PeerLog::writer_partitions(const eprosima::fastrtps::rtps::GUID_t& writer) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto it = writer_partitions_.find(writer);
  if (it == writer_partitions_.end()) return std::nullopt;
  return it->second;
}

PeerLog::Sink log_peers_found_again(std::string component) {
  return [component = std::move(component)](PeerEvent event, const std::string& peer) {
    if (event == PeerEvent::kFoundAgain) log_line(component, "peer " + peer + " found again after its lease had expired here");
  };
}

}  // namespace atc::wire
