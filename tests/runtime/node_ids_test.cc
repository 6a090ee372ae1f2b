// Participant ids of the one-host profile (idl/wire/node.h) with real
// participants: the supervisor's and the simulator's fixed ids are refused
// while another process of the domain holds them, and other processes take
// the free ids above them.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "idl/wire/node.h"
#include "idl/wire/port_claim.h"
#include "idl/wire/port_mapping.h"

namespace atc {
namespace {

std::string clean_profile() { return std::string(ATC_SOURCE_DIR) + "/deploy/qos/clean.xml"; }

/// The metatraffic unicast port of participant `id` in `domain` (the
/// standard ports, port_mapping.h: 7400 + 250 domain + 10 + 2 id); user traffic is the next.
std::uint16_t metatraffic_port(int domain, int id) { return static_cast<std::uint16_t>(7400 + 250 * domain + 10 + 2 * id); }

int bind_loopback(std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

/// Whether some participant holds the ports of id `id`.
bool holds_port(int domain, int id) {
  const int fd = bind_loopback(metatraffic_port(domain, id));
  if (fd >= 0) ::close(fd);
  return fd < 0;
}

/// Holds the two ports of an id, as another process's participant would.
class PortsTaken {
 public:
  PortsTaken(int domain, int id) : fds_{bind_loopback(metatraffic_port(domain, id)), bind_loopback(metatraffic_port(domain, id) + 1)} {}
  ~PortsTaken() {
    for (int fd : fds_) if (fd >= 0) ::close(fd);
  }
  bool ok() const { return fds_[0] >= 0 && fds_[1] >= 0; }

 private:
  int fds_[2];
};

TEST(NodeIds, AFixedIdThatIsTakenIsRefusedWithTheDomainNamed) {
  constexpr int kDomain = 107;
  wire::Node first({.domain_id = kDomain, .qos_profile = clean_profile(), .name = "first supervisor", .participant_id = wire::kSupervisorParticipantId});
  try {
    wire::Node second({.domain_id = kDomain, .qos_profile = clean_profile(), .name = "second supervisor", .participant_id = wire::kSupervisorParticipantId});
    FAIL() << "a second participant took the supervisor's id";
  } catch (const wire::WireError& e) {
    EXPECT_NE(std::string(e.what()).find("domain 107 is in use"), std::string::npos) << e.what();
  }
  // Any other process still joins, on the first free id from 2.
  wire::Node agent({.domain_id = kDomain, .qos_profile = clean_profile(), .name = "agent"});
  EXPECT_TRUE(holds_port(kDomain, 2));
  wire::Node sim({.domain_id = kDomain, .qos_profile = clean_profile(), .name = "sim", .participant_id = wire::kSimParticipantId});  // id 1 was left free
}

TEST(NodeIds, TheSearchForAFreeIdStartsAtTheHintAndWrapsAroundInsideTheDomain) {
  constexpr int kDomain = 108;
  wire::Node aircraft_8({.domain_id = kDomain, .qos_profile = clean_profile(), .name = "aircraft 8", .id_search_start = 8});
  EXPECT_TRUE(holds_port(kDomain, 10));
  EXPECT_FALSE(holds_port(kDomain, 2));
  {
    // 118 ids from 2 (the standard ports, port_mapping.h): hint 136 folds
    // onto 20, whose ports another process holds, so 21.
    const PortsTaken other(kDomain, 20);
    ASSERT_TRUE(other.ok());
    wire::Node aircraft_136({.domain_id = kDomain, .qos_profile = clean_profile(), .name = "aircraft 136", .id_search_start = 136});
    EXPECT_TRUE(holds_port(kDomain, 21));
  }
  // The last id of the domain is taken: the search wraps around to 2 and
  // never reaches the next domain's ports (id 120 of this domain).
  const int per_host = wire::participants_per_host(wire::PortMapping::kStandard);
  ASSERT_EQ(per_host, 120);
  const PortsTaken last(kDomain, per_host - 1);
  ASSERT_TRUE(last.ok());
  wire::Node aircraft_117({.domain_id = kDomain, .qos_profile = clean_profile(), .name = "aircraft 117", .id_search_start = 117});
  EXPECT_FALSE(holds_port(kDomain, per_host));
  EXPECT_TRUE(holds_port(kDomain, 2));
}

/// A child process that claims `ports` (port_claim.h) and waits to be
/// killed; its pid once the claim is taken, or -1.
pid_t child_claiming(std::vector<std::uint16_t> ports) {
  int ready[2];
  if (::pipe(ready) != 0) return -1;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(ready[0]);
    auto claim = wire::PortClaim::try_claim(ports);
    const char ok = claim ? 1 : 0;
    (void)!::write(ready[1], &ok, 1);
    for (;;) ::pause();
  }
  ::close(ready[1]);
  char ok = 0;
  const bool told = ::read(ready[0], &ok, 1) == 1;
  ::close(ready[0]);
  if (pid > 0 && !(told && ok == 1)) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, nullptr, 0);
    return -1;
  }
  return pid;
}

void kill_and_reap(pid_t pid) {
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
}

TEST(PortClaim, IsExclusiveAllOrNoneAndEndsWithItsHolder) {
  const std::vector<std::uint16_t> pair{31000, 31001};
  auto first = wire::PortClaim::try_claim(pair);
  ASSERT_TRUE(first.has_value());
  EXPECT_FALSE(wire::PortClaim::try_claim(std::vector<std::uint16_t>{31001}).has_value());
  // All or none: 31002 stays free when 31001 cannot be had.
  EXPECT_FALSE(wire::PortClaim::try_claim(std::vector<std::uint16_t>{31002, 31001}).has_value());
  EXPECT_TRUE(wire::PortClaim::try_claim(std::vector<std::uint16_t>{31002}).has_value());
  // Nobody may send to a claim: a local process addressing the name is refused.
  const int sender = ::socket(AF_UNIX, SOCK_DGRAM, 0);
  sockaddr_un to{};
  to.sun_family = AF_UNIX;
  const int n = std::snprintf(to.sun_path + 1, sizeof to.sun_path - 1, "atc-udp-port-%u", 31000u);
  const auto len = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + 1 + static_cast<std::size_t>(n));
  errno = 0;
  EXPECT_EQ(::sendto(sender, "x", 1, 0, reinterpret_cast<const sockaddr*>(&to), len), -1);
  EXPECT_EQ(errno, EPIPE);
  ::close(sender);
  first.reset();
  EXPECT_TRUE(wire::PortClaim::try_claim(pair).has_value());
  // Another process's claim, released by the kernel when SIGKILL ends it.
  const pid_t holder = child_claiming(pair);
  ASSERT_GT(holder, 0);
  EXPECT_FALSE(wire::PortClaim::try_claim(pair).has_value());
  kill_and_reap(holder);
  EXPECT_TRUE(wire::PortClaim::try_claim(pair).has_value());
}

TEST(NodeIds, AnIdAnotherProcessIsCreatingAParticipantOnIsSkipped) {
  // Its UDP ports are still free: only the claim says another process is
  // on its way to them (the race of port_claim.h).
  constexpr int kDomain = 97;
  const std::uint16_t port = metatraffic_port(kDomain, 10);
  const pid_t other = child_claiming({port, static_cast<std::uint16_t>(port + 1)});
  ASSERT_GT(other, 0);
  {
    wire::Node aircraft_8({.domain_id = kDomain, .qos_profile = clean_profile(), .name = "aircraft 8", .id_search_start = 8});
    EXPECT_FALSE(holds_port(kDomain, 10));
    EXPECT_TRUE(holds_port(kDomain, 11));
    // While it lives its own id is claimed too.
    EXPECT_FALSE(wire::PortClaim::try_claim(std::vector<std::uint16_t>{static_cast<std::uint16_t>(port + 2)}).has_value());
  }
  EXPECT_TRUE(wire::PortClaim::try_claim(std::vector<std::uint16_t>{static_cast<std::uint16_t>(port + 2)}).has_value());
  kill_and_reap(other);
}

}  // namespace
}  // namespace atc
