#pragma once
/// @file
/// Per-agent DDS-Security identities, minted when the agent starts.
///
/// The process that starts agents (the supervisor on one host, a launcher
/// on a LAN host) holds an agent-minting CA in its enclave,
/// KEYSTORE/enclaves/<minter>/minting_ca.{cert,key}.pem, issued by the
/// offline root identity CA and name-constrained to subjects under
/// OU=agents,O=atc-doda (deploy/security/make_keystore.sh). For each agent
/// start it makes a fresh P-256 key and a certificate of that CA:
///
///   subject  CN=aircraft_agent_<N>,OU=agents,O=atc-doda
///   SAN      URI:urn:atc-doda:agent:aircraft=<N>:run=<R>:incarnation=<I>:minter=<minter>
///   validity 5 minutes back (clock skew between hosts) to now + lifetime
///
/// and lays it out as a keystore of its own, which the agent is given as
/// --secure (nothing else about the agent changes):
///
///   DIR/r<R>_a<N>_i<I>/public -> KEYSTORE/public
///   DIR/r<R>_a<N>_i<I>/enclaves/aircraft_agent_<N>/{cert.pem, key.pem (0600), minted,
///                                                 permissions.p7s -> the slot's signed permissions}
///
/// What the agent may do is the permissions document of aircraft slot N,
/// signed in advance with the offline permissions CA (it grants publishing
/// in partition aircraft_N only); the minter holds no permissions key, so
/// a stolen minting key poses as agents and widens nothing.
///
/// The key lives on disk only until the agent's participant has read it:
/// release_minted_key() (called by Node once the participant exists)
/// removes it. Minting the next incarnation of aircraft N removes the
/// earlier one's directory, minting for another run removes the earlier
/// runs' whose key is gone (or was never read in a minute); the minter's
/// destructor removes DIR.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "idl/wire/security.h"

namespace atc::wire {

/// How long a minted agent certificate is valid. An agent lives from just
/// before its aircraft enters until it leaves, well under an hour of wall
/// time in lockstep and in real time at --time-scale 1; the certificate is
/// needed at every handshake (start, and a rediscovery after a partition),
/// so two hours cover an agent's life with a margin, and a stolen key is
/// worthless after that.
inline constexpr std::chrono::seconds kAgentIdentityLifetime{2 * 3600};
/// How far back a minted certificate starts: hosts' clocks differ a little.
inline constexpr std::chrono::seconds kAgentIdentityBackdate{300};

/// One agent start to mint for.
struct AgentStart {
  std::uint32_t aircraft = 0;
  std::uint64_t run_id = 0;
  std::uint32_t incarnation = 0;
};

class AgentMinter final {
 public:
  /// Mints with the minting CA of identity `minter` ("supervisor",
  /// "launcher_<host>") of `keystore`, into `dir` (made 0700; an old one
  /// is removed first: it holds only what a previous minter left). Minting
  /// is off (enabled() false) for an empty keystore or one whose enclave
  /// has no minting CA; then agents use the keystore as it is. An unusable
  /// minting CA does not throw here: every mint() throws its WireError
  /// "security: FILE: reason", where a failed agent start is handled.
  AgentMinter(std::string keystore, std::string minter, std::filesystem::path dir,
              std::chrono::seconds lifetime = kAgentIdentityLifetime);
  ~AgentMinter();
  AgentMinter(const AgentMinter&) = delete;
  AgentMinter& operator=(const AgentMinter&) = delete;

  bool enabled() const { return ca_ != nullptr; }

  /// Mints an identity for `start`; returns the keystore directory to pass
  /// to its agent as --secure. Throws WireError naming the file and reason
  /// (no permissions for the aircraft slot, a write that failed).
  /// `now` moves the validity window (tests: an expired identity).
  std::string mint(const AgentStart& start,
                   std::chrono::system_clock::time_point now = std::chrono::system_clock::now());

  /// An agent's command line with its own identity: the value of its
  /// --secure replaced by mint(start). Unchanged if minting is off.
  void use_for_agent(std::vector<std::string>& argv, const AgentStart& start);

 private:
  struct Ca;
  void forget_earlier(const AgentStart& start);

  std::string keystore_;
  std::string minter_;
  std::filesystem::path dir_;
  std::chrono::seconds lifetime_;
  std::unique_ptr<Ca> ca_;  // null: minting is off
  std::string error_;       // why the minting CA cannot be used ("": it can)
  bool made_dir_ = false;
};

/// The name of the marker file of a minted enclave.
inline constexpr const char* kMintedMarker = "minted";

/// After the participant of `c` has read its identity: removes its private
/// key if the identity was minted (pre-made keystores are never touched).
/// Fast DDS 2.9 reads the key once, when the participant is created.
void release_minted_key(const SecurityConfig& c);

}  // namespace atc::wire
