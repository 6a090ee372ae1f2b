// The advisory binding's parsing (idl/wire/security.h): a writer speaks for
// an aircraft only through exactly one literal partition "aircraft_N".
// Fast DDS matches partitions as patterns both ways, so access control lets
// agent 3 create a writer in "aircraft_*" or "aircraft_[03]"; such a writer
// must bind to no aircraft here.
//
// Agent identities minted at start (idl/wire/agent_minting.h), on a
// keystore made by deploy/security/make_keystore.sh: subject, validity
// window, a permissions document granting exactly aircraft N's partition,
// both verified with the openssl command against the keystore's CAs; an
// expired one and one outside the minting CA's name constraints refused
// with their reason; the key 0600, gone once the participant has read it.
#include <gtest/gtest.h>
#include <openssl/pem.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "idl/wire/agent_minting.h"
#include "idl/wire/security.h"

namespace atc::wire {
namespace {

TEST(AdvisoryBinding, OneLiteralPartitionNamesTheAircraft) {
  EXPECT_EQ(advisory_partition(17), "aircraft_17");
  EXPECT_EQ(aircraft_of_partitions({"aircraft_17"}), 17u);
  EXPECT_EQ(aircraft_of_partitions({"aircraft_0"}), 0u);
}

TEST(AdvisoryBinding, PatternsSecondPartitionsAndJunkBindNothing) {
  for (const std::vector<std::string>& p : std::vector<std::vector<std::string>>{
           {}, {""}, {"aircraft_*"}, {"aircraft_[03]"}, {"aircraft_?"}, {"aircraft_3", "aircraft_0"},
           {"aircraft_"}, {"aircraft_03"}, {"aircraft_-1"}, {"aircraft_99999999999"}, {"host_1"}}) {
    EXPECT_FALSE(aircraft_of_partitions(p).has_value()) << (p.empty() ? "(none)" : p[0]);
  }
}

TEST(RoleGrants, EachRoleNeedsItsOwnTopicsOnly) {
  EXPECT_EQ(role_grants(agent_identity(4)).publish, std::vector<std::string>{"atc/speed_advisory@aircraft_4"});
  EXPECT_EQ(role_grants("airspace_sim").publish.front(), "atc/radar_sweep");
  EXPECT_EQ(role_grants("supervisor").publish, (std::vector<std::string>{"atc/launch_request", "atc/agent_roster"}));
  EXPECT_EQ(role_grants(launcher_identity("h1")).subscribe, std::vector<std::string>{"atc/launch_request"});
  EXPECT_THROW(role_grants("aircraft_agent_x"), WireError);
  EXPECT_THROW(role_grants("mallory"), WireError);
}

namespace fs = std::filesystem;

/// Output and exit status of a shell command.
std::pair<std::string, int> run(const std::string& command) {
  std::array<char, 4096> buf{};
  std::string out;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (p == nullptr) return {"popen failed", -1};
  while (std::fgets(buf.data(), buf.size(), p) != nullptr) out += buf.data();
  return {out, ::pclose(p)};
}

/// A keystore with 4 aircraft slots, made once for these tests.
class MintedIdentity : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("atc_mint_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    const auto [out, code] = run("bash " + std::string(ATC_SOURCE_DIR) + "/deploy/security/make_keystore.sh --out " +
                                 (root_ / "ks").string() + " --aircraft 4");
    ASSERT_EQ(code, 0) << out;
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }
  static fs::path ks() { return root_ / "ks"; }
  static fs::path enclave(const std::string& minted, std::uint32_t aircraft) {
    return fs::path(minted) / "enclaves" / agent_identity(aircraft);
  }
  static inline fs::path root_;
};

struct X509Free {
  void operator()(X509* x) const { X509_free(x); }
};
std::unique_ptr<X509, X509Free> load_cert(const fs::path& p) {
  FILE* f = std::fopen(p.c_str(), "r");
  if (f == nullptr) return nullptr;
  X509* x = PEM_read_X509(f, nullptr, nullptr, nullptr);
  std::fclose(f);
  return std::unique_ptr<X509, X509Free>(x);
}

/// Seconds from now to `t` (negative: in the past).
long seconds_from_now(const ASN1_TIME* t) {
  int days = 0, secs = 0;
  ASN1_TIME_diff(&days, &secs, nullptr, t);
  return days * 86400L + secs;
}

TEST_F(MintedIdentity, SubjectNamesTheAircraftAndTheRunWithinAShortWindow) {
  AgentMinter m(ks().string(), "supervisor", root_ / "m1");
  ASSERT_TRUE(m.enabled());
  const std::string dir = m.mint({.aircraft = 3, .run_id = 77, .incarnation = 1});
  const auto cert = load_cert(enclave(dir, 3) / "cert.pem");
  ASSERT_TRUE(cert);
  const auto [subject, code] = run("openssl x509 -noout -subject -nameopt RFC2253 -in " + (enclave(dir, 3) / "cert.pem").string());
  EXPECT_EQ(subject, "subject=CN=aircraft_agent_3,OU=agents,O=atc-doda\n");
  EXPECT_NEAR(seconds_from_now(X509_get0_notBefore(cert.get())), -kAgentIdentityBackdate.count(), 5);
  EXPECT_NEAR(seconds_from_now(X509_get0_notAfter(cert.get())), kAgentIdentityLifetime.count(), 5);
  const auto [san, c2] = run("openssl x509 -noout -ext subjectAltName -in " + (enclave(dir, 3) / "cert.pem").string());
  EXPECT_NE(san.find("URI:urn:atc-doda:agent:aircraft=3:run=77:incarnation=1:minter=supervisor"), std::string::npos) << san;
  EXPECT_EQ(X509_check_ca(cert.get()), 0) << "a minted identity must not be a CA";
}

TEST_F(MintedIdentity, CertificateVerifiesThroughTheMintingCaOnly) {
  AgentMinter m(ks().string(), "supervisor", root_ / "m2");
  const fs::path cert = enclave(m.mint({.aircraft = 2, .run_id = 5}), 2) / "cert.pem";
  const std::string bundle = (ks() / "public" / "identity_ca.cert.pem").string();
  // As Fast DDS verifies (PKIDH.cpp): the bundle of the root and the minting CAs, policy check, self-signature check.
  const auto [ok, code] = run("openssl verify -policy_check -check_ss_sig -CAfile " + bundle + " " + cert.string());
  EXPECT_EQ(code, 0) << ok;
  EXPECT_NE(ok.find(": OK"), std::string::npos) << ok;
  const auto [bad, bad_code] = run("openssl verify -CAfile " + (ks() / "private" / "identity_root_ca.cert.pem").string() +
                                   " " + cert.string());
  EXPECT_NE(bad_code, 0) << "the root alone does not know the minting CA: " << bad;
  EXPECT_NO_THROW(check_identity({fs::path(cert).parent_path().parent_path().parent_path().string(), agent_identity(2)}));
}

TEST_F(MintedIdentity, PermissionsGrantExactlyItsAircraftsPartition) {
  AgentMinter m(ks().string(), "supervisor", root_ / "m3");
  const fs::path e = enclave(m.mint({.aircraft = 1, .run_id = 5}), 1);
  const auto [xml, code] = run("openssl smime -verify -text -in " + (e / "permissions.p7s").string() + " -CAfile " +
                               (ks() / "public" / "permissions_ca.cert.pem").string());
  ASSERT_EQ(code, 0) << xml;
  EXPECT_NE(xml.find("<subject_name>CN=aircraft_agent_1,OU=agents,O=atc-doda</subject_name>"), std::string::npos) << xml;
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto at = xml.find(what); at != std::string::npos; at = xml.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<publish>"), 1u) << xml;
  EXPECT_EQ(count("<partition>"), 1u) << xml;
  EXPECT_EQ(count("<partition>aircraft_1</partition>"), 1u) << xml;
  EXPECT_EQ(count("<topic>atc/speed_advisory</topic>"), 1u) << xml;
  EXPECT_EQ(count("<subscribe>"), 1u) << xml;
  EXPECT_EQ(count("<topic>atc/radar_sweep</topic>"), 1u) << xml;
  EXPECT_EQ(count("<default>DENY</default>"), 1u) << xml;
  const auto [other, other_code] = run("openssl smime -verify -text -in " + (e / "permissions.p7s").string() +
                                       " -CAfile " + (ks() / "public" / "identity_ca.cert.pem").string());
  EXPECT_NE(other_code, 0) << "signed by the permissions CA, not an identity CA: " << other;
}

TEST_F(MintedIdentity, ExpiredIsRefusedWithItsReason) {
  AgentMinter m(ks().string(), "supervisor", root_ / "m4");
  const auto three_hours_ago = std::chrono::system_clock::now() - std::chrono::hours(3);
  const std::string dir = m.mint({.aircraft = 0, .run_id = 9}, three_hours_ago);
  try {
    check_identity({dir, agent_identity(0)});
    FAIL() << "an expired minted identity passed";
  } catch (const WireError& e) {
    EXPECT_NE(std::string(e.what()).find("cert.pem: expired: a minted agent identity"), std::string::npos) << e.what();
  }
}

TEST_F(MintedIdentity, MintingCaCannotCertifyAnythingButAgents) {
  // The minting CA's key signs a certificate for the supervisor's subject:
  // its name constraints (OU=agents) refuse it, here and in Fast DDS.
  AgentMinter m(ks().string(), "supervisor", root_ / "m5");
  const fs::path e = enclave(m.mint({.aircraft = 0, .run_id = 9}), 0);
  const fs::path ca = ks() / "enclaves" / "supervisor";
  const auto [out, code] = run("cd " + root_.string() + " && openssl req -new -key " + (e / "key.pem").string() +
                               " -subj /O=atc-doda/CN=supervisor -out forged.csr && openssl x509 -req -days 1 -in forged.csr"
                               " -CA " + (ca / "minting_ca.cert.pem").string() + " -CAkey " +
                               (ca / "minting_ca.key.pem").string() + " -set_serial 99 -out " + (e / "cert.pem").string());
  ASSERT_EQ(code, 0) << out;
  try {
    check_identity({fs::path(e).parent_path().parent_path().string(), agent_identity(0)});
    FAIL() << "a minting CA certified a non-agent subject";
  } catch (const WireError& err) {
    EXPECT_NE(std::string(err.what()).find("is outside what its CA may certify"), std::string::npos) << err.what();
  }
}

TEST_F(MintedIdentity, KeyIsPrivateAndGoneOnceRead) {
  const fs::path dir = root_ / "m6";
  {
    AgentMinter m(ks().string(), "supervisor", dir);
    const std::string first = m.mint({.aircraft = 2, .run_id = 5, .incarnation = 0});
    const fs::path key = enclave(first, 2) / "key.pem";
    struct stat st {};
    ASSERT_EQ(::stat(key.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0600u);
    ASSERT_EQ(::stat(first.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0700u);
    ASSERT_EQ(::stat(dir.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0700u);
    release_minted_key({first, agent_identity(2)});
    EXPECT_FALSE(fs::exists(key));
    EXPECT_TRUE(fs::exists(enclave(first, 2) / "cert.pem"));
    const std::string second = m.mint({.aircraft = 2, .run_id = 5, .incarnation = 1});
    EXPECT_FALSE(fs::exists(first)) << "the previous incarnation's identity stays";
    const std::string starting = m.mint({.aircraft = 3, .run_id = 5});
    release_minted_key({second, agent_identity(2)});
    m.mint({.aircraft = 1, .run_id = 6});
    EXPECT_FALSE(fs::exists(second)) << "another run's identity whose key was read stays";
    EXPECT_TRUE(fs::exists(enclave(starting, 3) / "key.pem")) << "another run's agent that may be starting lost its key";
  }
  EXPECT_FALSE(fs::exists(dir)) << "the minter's directory outlives it";
  release_minted_key({ks().string(), "supervisor"});  // a pre-made identity: never touched
  EXPECT_TRUE(fs::exists(ks() / "enclaves" / "supervisor" / "key.pem"));
}

TEST_F(MintedIdentity, ReplacesTheAgentsSecureArgumentAndNamesAMissingSlot) {
  AgentMinter m(ks().string(), "supervisor", root_ / "m7");
  std::vector<std::string> argv{"aircraft_agent", "--aircraft-id", "3", "--secure", ks().string(), "--seed", "1"};
  m.use_for_agent(argv, {.aircraft = 3, .run_id = 1});
  EXPECT_EQ(argv[4], (root_ / "m7" / "r1_a3_i0").string());
  EXPECT_EQ(argv[6], "1");
  try {
    m.mint({.aircraft = 4, .run_id = 1});
    FAIL() << "minted for an aircraft slot the keystore does not have";
  } catch (const WireError& e) {
    EXPECT_NE(std::string(e.what()).find("aircraft_agent_4/permissions.p7s: missing: the keystore has no aircraft slot 4"),
              std::string::npos) << e.what();
  }
  AgentMinter off("", "supervisor", root_ / "m8");
  EXPECT_FALSE(off.enabled());
  std::vector<std::string> plain{"aircraft_agent", "--secure", "KS"};
  off.use_for_agent(plain, {.aircraft = 3});
  EXPECT_EQ(plain[2], "KS");
  EXPECT_FALSE(fs::exists(root_ / "m8"));
}

TEST_F(MintedIdentity, WhatAKilledMinterLeftIsRemovedByTheNext) {
  const fs::path dir = root_ / "m9";
  fs::create_directories(dir / "r1_a0_i0" / "enclaves" / "aircraft_agent_0");
  std::ofstream(dir / "r1_a0_i0" / "enclaves" / "aircraft_agent_0" / "key.pem") << "left by a killed run\n";
  AgentMinter m(ks().string(), "supervisor", dir);
  EXPECT_TRUE(fs::is_directory(dir));
  EXPECT_FALSE(fs::exists(dir / "r1_a0_i0"));
}

TEST_F(MintedIdentity, SlotWithoutKeyNamesMinting) {
  try {
    check_identity({ks().string(), agent_identity(1)});
    FAIL() << "a permissions-only slot passed";
  } catch (const WireError& e) {
    EXPECT_NE(std::string(e.what()).find("holds only the permissions of aircraft slot 'aircraft_agent_1'"),
              std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace atc::wire
