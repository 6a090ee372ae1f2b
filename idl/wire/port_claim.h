#pragma once
/// @file
/// A claim of UDP ports among this project's processes on one host (one
/// network namespace), taken before a participant is created on them.
///
/// Why: checking that a participant id's ports are free and then creating
/// the participant is a race. Two agents starting at once on one id each
/// bound one of its two ports, and Fast DDS 2.9 created both participants.
/// The one that kept the id (it held both ports a moment later) refused
/// every DDS-Security handshake message ("No Reader accepts this message
/// (directed to: 0.2.1.c4)", its stateless reader), so it never matched
/// the simulator and its aircraft waited 30 s for a replacement. Seen in
/// ~1 secure run of case B in 3 while a participant outside the run (a
/// viewer, an attacker) held id 2 and shifted the agents' ids onto one
/// another's.
///
/// A claim is an abstract Unix socket named after the port: binding it is
/// atomic and exclusive, the kernel releases it when the process ends (also
/// by SIGKILL), and it leaves no file behind. Abstract sockets belong to the
/// network namespace, as the UDP ports do. Processes of other programs do
/// not take claims; the bind test of the ports (node.cc) covers them.
///
/// Who may send to a claim: nobody. Its socket is shut for reading, so a
/// datagram sent to the name is refused (EPIPE), never queued. A local
/// process that takes the names first only denies those ids, as binding the
/// UDP ports would: the id search goes on to the next.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace atc::wire {

class PortClaim final {
 public:
  /// Claims every port of `ports`, or none: nullopt if another claim (of
  /// this or another process) holds one of them.
  static std::optional<PortClaim> try_claim(std::span<const std::uint16_t> ports);

  PortClaim(PortClaim&& other) noexcept;
  PortClaim& operator=(PortClaim&& other) noexcept;
  PortClaim(const PortClaim&) = delete;
  PortClaim& operator=(const PortClaim&) = delete;
  ~PortClaim();  // releases the ports

 private:
  explicit PortClaim(std::vector<int> fds) : fds_(std::move(fds)) {}
  void release();
  std::vector<int> fds_;
};

}  // namespace atc::wire
