// Participant ids of the one-host profile (idl/wire/node.h) with real
// participants: the supervisor's and the simulator's fixed ids are refused
// while another process of the domain holds them, and other processes take
// the free ids above them.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <string>

#include "idl/wire/node.h"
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

}  // namespace
}  // namespace atc
