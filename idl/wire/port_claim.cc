#include "idl/wire/port_claim.h"

#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstddef>
#include <cstdio>
#include <cstring>
#include <utility>

namespace atc::wire {
namespace {

/// A socket bound to the abstract name "atc-udp-port-<port>"; -1 if taken.
int claim_one(std::uint16_t port) {
  // Close on exec: a program this process starts does not hold its ports.
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  // sun_path[0] = '\0': the abstract namespace, no file.
  const int n = std::snprintf(a.sun_path + 1, sizeof a.sun_path - 1, "atc-udp-port-%u", static_cast<unsigned>(port));
  const auto len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + 1 + static_cast<std::size_t>(n));
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), len) != 0) {
    ::close(fd);
    return -1;
  }
  // A name, not a mailbox: anyone on the host may address it, so it
  // receives nothing (a sender gets EPIPE) instead of queueing what
  // nobody reads.
  ::shutdown(fd, SHUT_RD);
  return fd;
}

}  // namespace

std::optional<PortClaim> PortClaim::try_claim(std::span<const std::uint16_t> ports) {
  std::vector<int> fds;
  for (std::uint16_t p : ports) {
    const int fd = claim_one(p);
    if (fd < 0) {
      for (int held : fds) ::close(held);
      return std::nullopt;
    }
    fds.push_back(fd);
  }
  return PortClaim(std::move(fds));
}

PortClaim::PortClaim(PortClaim&& other) noexcept : fds_(std::exchange(other.fds_, {})) {}

PortClaim& PortClaim::operator=(PortClaim&& other) noexcept {
  if (this != &other) {
    release();
    fds_ = std::exchange(other.fds_, {});
  }
  return *this;
}

PortClaim::~PortClaim() { release(); }

void PortClaim::release() {
  for (int fd : fds_) ::close(fd);
  fds_.clear();
}

}  // namespace atc::wire
