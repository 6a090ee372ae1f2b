#pragma once
/// @file
/// DDS-Security for one participant, from a keystore made by
/// deploy/security/make_keystore.sh (layout in deploy/security/README.md):
///
///   KEYSTORE/public/{identity_ca.cert.pem, permissions_ca.cert.pem, governance.p7s[, identity_crl.pem]}
///   KEYSTORE/enclaves/IDENTITY/{cert.pem, key.pem, permissions.p7s}
///
/// identity_ca.cert.pem is a bundle: the root identity CA, then the
/// agent-minting CA of each host, which certify agents only (an agent's
/// identity is minted when it starts, agent_minting.h).
///
/// check_identity() reads those files before anything starts and names the
/// first file that is missing, expired, revoked, signed by the wrong CA,
/// readable by others (a key) or does not grant what the identity's role
/// needs; a wrong subject name would otherwise fail participant creation
/// without a word. apply_security() switches a participant's QoS to the
/// builtin plugins (PKI-DH, Access-Permissions, AES-GCM-GMAC).
///
/// Identities, one per role: "supervisor", "airspace_sim",
/// "aircraft_agent_N" (may advise aircraft N only: its writer lives in the
/// partition advisory_partition(N), which only its permissions grant;
/// minted per start), "launcher_HOST".

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "idl/wire/qos_profile.h"

namespace atc::wire {

/// Which keystore and which identity in it; an empty keystore means plain DDS.
struct SecurityConfig {
  std::string keystore;
  std::string identity;
  bool enabled() const { return !keystore.empty(); }
};

/// The advisory partition of aircraft `id`: "aircraft_<id>".
std::string advisory_partition(std::uint32_t aircraft_id);
/// The partition every advisory reader (simulator, supervisor) subscribes to.
inline constexpr const char* kAllAdvisoryPartitions = "aircraft_*";
/// The aircraft an advisory writer is bound to: its partitions must be
/// exactly one literal "aircraft_<N>" (no wildcard, no second entry). With
/// security on, access control has checked that its permissions grant it.
std::optional<std::uint32_t> aircraft_of_partitions(const std::vector<std::string>& partitions);

/// The partition of host `host`'s launcher writers (announce, status):
/// "host_<host>", granted only to launcher_<host>; supervisors read "host_*".
std::string host_partition(const std::string& host);
inline constexpr const char* kAllHostPartitions = "host_*";
/// The host a launcher writer is bound to: exactly one partition "host_<H>"
/// with H of letters, digits, '.', '_', '-' only (no pattern).
std::optional<std::string> host_of_partitions(const std::vector<std::string>& partitions);

/// The identity of the agent of aircraft `id`: "aircraft_agent_<id>".
std::string agent_identity(std::uint32_t aircraft_id);
/// The identity of the launcher of host `host`: "launcher_<host>".
std::string launcher_identity(const std::string& host);

/// What the role of `identity` must be granted: topic names to publish and
/// to subscribe, each "TOPIC" or "TOPIC@PARTITION". Throws WireError for an
/// identity that names no role.
struct RoleGrants {
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};
RoleGrants role_grants(const std::string& identity);

/// Checks the keystore files of `c` (see the file comment). Throws
/// WireError "security: FILE: reason".
void check_identity(const SecurityConfig& c);

/// Adds the dds.sec.* properties of `c` to `qos` (file:// URIs, absolute).
/// Does nothing when `c` is not enabled.
void apply_security(const SecurityConfig& c, eprosima::fastdds::dds::DomainParticipantQos& qos);

}  // namespace atc::wire
