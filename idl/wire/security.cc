#include "idl/wire/security.h"

#include <fnmatch.h>
#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <openssl/x509v3.h>
#include <sys/stat.h>
#include <tinyxml2.h>

#include <charconv>
#include <ctime>
#include <filesystem>
#include <memory>

#include "idl/wire/openssl_handles.h"

namespace atc::wire {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& file, const std::string& why) {
  throw WireError("security: " + file.string() + ": " + why);
}

using ossl::X509Ptr;
using ossl::BioPtr;
using ossl::KeyPtr;
using ossl::CrlPtr;
using ossl::Pkcs7Ptr;
using ossl::StorePtr;
using ossl::Deleter;
std::string openssl_reason() { return ossl::last_error(); }

/// A keystore file: present, a regular file, and not writable by others
/// (anyone who can rewrite it can change the policy or the identity).
BioPtr open_file(const fs::path& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) fail(file, "missing");
  if (!S_ISREG(st.st_mode)) fail(file, "not a regular file");
  if ((st.st_mode & (S_IWGRP | S_IWOTH)) != 0) fail(file, "writable by group or others (chmod go-w)");
  BioPtr bio(BIO_new_file(file.c_str(), "r"));
  if (!bio) fail(file, "cannot be read" + openssl_reason());
  return bio;
}

X509Ptr read_cert(const fs::path& file) {
  X509Ptr cert(PEM_read_bio_X509(open_file(file).get(), nullptr, nullptr, nullptr));
  if (!cert) fail(file, "not a PEM X.509 certificate" + openssl_reason());
  return cert;
}

void check_dates(const fs::path& file, const X509* cert) {
  if (X509_cmp_current_time(X509_get0_notBefore(cert)) > 0) fail(file, "not valid yet (check the clock)");
  if (X509_cmp_current_time(X509_get0_notAfter(cert)) < 0) fail(file, "expired (make a new one: deploy/security/README.md)");
}

/// The identity CAs of `file` as Fast DDS loads them (FileProvider::load_ca):
/// every certificate in it trusted, every CRL in it added.
StorePtr read_ca_bundle(const fs::path& file, bool& has_crls) {
  BioPtr in = open_file(file);
  using InfoStack = STACK_OF(X509_INFO);
  std::unique_ptr<InfoStack, void (*)(InfoStack*)> infos(PEM_X509_INFO_read_bio(in.get(), nullptr, nullptr, nullptr),
                                                          [](InfoStack* s) { sk_X509_INFO_pop_free(s, X509_INFO_free); });
  if (!infos) fail(file, "not PEM certificates" + openssl_reason());
  StorePtr store(X509_STORE_new());
  int certs = 0;
  has_crls = false;
  for (int i = 0; i < sk_X509_INFO_num(infos.get()); ++i) {
    const X509_INFO* info = sk_X509_INFO_value(infos.get(), i);
    if (info->x509 != nullptr) certs += X509_STORE_add_cert(store.get(), info->x509) == 1 ? 1 : 0;
    if (info->crl != nullptr) has_crls = X509_STORE_add_crl(store.get(), info->crl) == 1 || has_crls;
  }
  if (certs == 0) fail(file, "holds no certificate");
  return store;
}

std::string subject_of(const X509* cert) {
  char buf[256];
  X509_NAME_oneline(X509_get_subject_name(cert), buf, sizeof buf);
  return buf;
}

/// `cert` verifies against the identity CAs `trusted` with the flags Fast DDS
/// uses in every handshake (PKIDH.cpp verify_certificate): the root, or a
/// minting CA the root issued whose name constraints admit the subject.
void check_chain(const fs::path& file, X509* cert, X509_STORE* trusted, bool crls, const fs::path& ca_file) {
  std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>> ctx(X509_STORE_CTX_new());
  if (!ctx || X509_STORE_CTX_init(ctx.get(), trusted, cert, nullptr) != 1) fail(file, "cannot be verified" + openssl_reason());
  X509_STORE_CTX_set_flags(ctx.get(), (crls ? X509_V_FLAG_CRL_CHECK : 0) | X509_V_FLAG_CHECK_SS_SIGNATURE |
                                          X509_V_FLAG_POLICY_CHECK);
  if (X509_verify_cert(ctx.get()) == 1) return;
  ERR_clear_error();
  const int error = X509_STORE_CTX_get_error(ctx.get());
  const X509* at = X509_STORE_CTX_get_current_cert(ctx.get());
  const std::string issuer = at != nullptr && at != cert ? " '" + subject_of(at) + "'" : "";
  switch (error) {
    case X509_V_ERR_CERT_REVOKED:
      fail(file, "revoked (listed in the CRL of its CA" + issuer + ")");
    case X509_V_ERR_CERT_HAS_EXPIRED:
      fail(file, "its issuing CA" + issuer + " expired (make a new one: deploy/security/README.md)");
    case X509_V_ERR_PERMITTED_VIOLATION:
    case X509_V_ERR_EXCLUDED_VIOLATION:
      fail(file, "its subject '" + subject_of(cert) + "' is outside what its CA may certify (a minting CA certifies "
                 "agents only: OU=agents,O=atc-doda)");
    case X509_V_ERR_UNABLE_TO_GET_CRL:
      fail(file, "no revocation list of its CA in " + ca_file.string() +
                     " (make_keystore.sh --revoke writes one for every CA; copy public/ to every host)");
    default:
      fail(file, "not signed by the CA " + ca_file.string() + " (" + X509_verify_cert_error_string(error) + ")");
  }
}

std::string rfc2253_subject(const X509* cert) {
  BioPtr out(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(out.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

/// The text of an S/MIME document signed by `ca`; fails naming `file` otherwise.
std::string verified_document(const fs::path& file, const fs::path& ca_file, X509* ca) {
  BIO* content = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(open_file(file).get(), &content));
  BioPtr content_owner(content);
  if (!p7) fail(file, "not an S/MIME signed document" + openssl_reason());
  StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  BioPtr out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1) {
    fail(file, "signature does not verify against the permissions CA " + ca_file.string() + openssl_reason());
  }
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

/// "2026-12-17T07:00:00" (UTC) as a time; nullopt if malformed.
std::optional<std::time_t> parse_utc(const char* text) {
  std::tm tm{};
  if (text == nullptr || ::strptime(text, "%Y-%m-%dT%H:%M:%S", &tm) == nullptr) return std::nullopt;
  return ::timegm(&tm);
}

const char* text_of(const tinyxml2::XMLElement* e) { return e && e->GetText() ? e->GetText() : ""; }

/// Whether one <publish> or <subscribe> criteria grants `need` ("TOPIC[@PARTITION]").
bool criteria_grants(const tinyxml2::XMLElement* criteria, const std::string& need) {
  const auto at = need.find('@');
  const std::string topic = need.substr(0, at);
  bool topic_ok = false;
  if (const auto* topics = criteria->FirstChildElement("topics")) {
    for (const auto* t = topics->FirstChildElement("topic"); t; t = t->NextSiblingElement("topic")) {
      topic_ok = topic_ok || ::fnmatch(text_of(t), topic.c_str(), 0) == 0;
    }
  }
  if (!topic_ok) return false;
  const auto* partitions = criteria->FirstChildElement("partitions");
  if (at == std::string::npos) return partitions == nullptr;  // the default partition
  if (partitions == nullptr) return false;
  const std::string partition = need.substr(at + 1);
  for (const auto* p = partitions->FirstChildElement("partition"); p; p = p->NextSiblingElement("partition")) {
    if (partition == text_of(p)) return true;
  }
  return false;
}

/// Checks the permissions document: a grant for `subject`, valid now, that
/// allows every topic the role needs.
void check_permissions(const fs::path& file, const std::string& xml, const std::string& subject,
                       const std::string& identity) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) fail(file, std::string("not XML: ") + doc.ErrorStr());
  const auto* perms = doc.RootElement() ? doc.RootElement()->FirstChildElement("permissions") : nullptr;
  if (perms == nullptr) fail(file, "no <permissions> element");
  const tinyxml2::XMLElement* grant = nullptr;
  for (const auto* g = perms->FirstChildElement("grant"); g; g = g->NextSiblingElement("grant")) {
    if (subject == text_of(g->FirstChildElement("subject_name"))) grant = g;
  }
  if (grant == nullptr) {
    fail(file, "no grant for the certificate's subject '" + subject + "' (subject names are compared in RFC 2253 order)");
  }
  const auto* validity = grant->FirstChildElement("validity");
  const auto from = parse_utc(text_of(validity ? validity->FirstChildElement("not_before") : nullptr));
  const auto until = parse_utc(text_of(validity ? validity->FirstChildElement("not_after") : nullptr));
  if (!from || !until) fail(file, "the grant's <validity> is missing or not YYYY-MM-DDTHH:MM:SS");
  const std::time_t now = std::time(nullptr);
  if (now < *from) fail(file, "the grant is not valid yet (check the clock)");
  if (now > *until) fail(file, "the grant expired (make a new one: deploy/security/README.md)");
  const RoleGrants needs = role_grants(identity);
  const auto granted = [&](const std::string& need, const char* kind) {
    for (const auto* rule = grant->FirstChildElement("allow_rule"); rule; rule = rule->NextSiblingElement("allow_rule")) {
      for (const auto* c = rule->FirstChildElement(kind); c; c = c->NextSiblingElement(kind)) {
        if (criteria_grants(c, need)) return true;
      }
    }
    return false;
  };
  for (const auto& need : needs.publish) {
    if (!granted(need, "publish")) fail(file, "does not allow role " + identity + " to publish " + need);
  }
  for (const auto& need : needs.subscribe) {
    if (!granted(need, "subscribe")) fail(file, "does not allow role " + identity + " to subscribe to " + need);
  }
}

struct Files {
  fs::path identity_ca, permissions_ca, governance, crl, cert, key, permissions;
};

Files files_of(const SecurityConfig& c) {
  const fs::path root = fs::absolute(c.keystore);
  const fs::path enclave = root / "enclaves" / c.identity;
  return {root / "public" / "identity_ca.cert.pem", root / "public" / "permissions_ca.cert.pem",
          root / "public" / "governance.p7s",       root / "public" / "identity_crl.pem",
          enclave / "cert.pem",                     enclave / "key.pem",
          enclave / "permissions.p7s"};
}

std::string uri(const fs::path& p) { return "file://" + p.string(); }

bool all_digits(const std::string& s) {
  return !s.empty() && s.size() < 10 && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

std::string advisory_partition(std::uint32_t aircraft_id) { return "aircraft_" + std::to_string(aircraft_id); }

std::optional<std::uint32_t> aircraft_of_partitions(const std::vector<std::string>& partitions) {
  constexpr std::string_view kPrefix = "aircraft_";
  if (partitions.size() != 1 || !partitions[0].starts_with(kPrefix)) return std::nullopt;
  const std::string digits = partitions[0].substr(kPrefix.size());
  if (!all_digits(digits) || (digits.size() > 1 && digits[0] == '0')) return std::nullopt;
  std::uint32_t id = 0;
  std::from_chars(digits.data(), digits.data() + digits.size(), id);
  return id;
}

std::string host_partition(const std::string& host) { return "host_" + host; }

std::optional<std::string> host_of_partitions(const std::vector<std::string>& partitions) {
  constexpr std::string_view kPrefix = "host_";
  if (partitions.size() != 1 || !partitions[0].starts_with(kPrefix) || partitions[0].size() == kPrefix.size()) {
    return std::nullopt;
  }
  const std::string host = partitions[0].substr(kPrefix.size());
  const bool plain = host.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") ==
                     std::string::npos;
  return plain ? std::optional<std::string>(host) : std::nullopt;
}

std::string agent_identity(std::uint32_t aircraft_id) { return "aircraft_agent_" + std::to_string(aircraft_id); }
std::string launcher_identity(const std::string& host) { return "launcher_" + host; }

RoleGrants role_grants(const std::string& identity) {
  if (identity == "supervisor") {
    return {{"atc/launch_request", "atc/agent_roster"},
            {"atc/aircraft_lifecycle", "atc/separation_event", "atc/sim_clock",
             std::string("atc/speed_advisory@") + kAllAdvisoryPartitions, "atc/radar_sweep",
             std::string("atc/host_announce@") + kAllHostPartitions, std::string("atc/launch_status@") + kAllHostPartitions}};
  }
  if (identity == "airspace_sim") {
    return {{"atc/radar_sweep", "atc/aircraft_state", "atc/sim_clock", "atc/aircraft_lifecycle", "atc/separation_event"},
            {std::string("atc/speed_advisory@") + kAllAdvisoryPartitions, "atc/agent_roster"}};
  }
  if (identity.starts_with("aircraft_agent_") && all_digits(identity.substr(15))) {
    return {{"atc/speed_advisory@aircraft_" + identity.substr(15)}, {"atc/radar_sweep"}};
  }
  if (identity.starts_with("launcher_") && identity.size() > 9) {
    const std::string partition = host_partition(identity.substr(9));
    return {{"atc/host_announce@" + partition, "atc/launch_status@" + partition}, {"atc/launch_request"}};
  }
  if (identity == "observer") return {{}, {"atc/aircraft_state", "atc/sim_clock"}};
  if (identity == "atc_view") return {{}, {"atc/radar_sweep", "atc/separation_event", "atc/aircraft_lifecycle", "atc/sim_clock"}};
  throw WireError("security: identity '" + identity +
                  "' names no role (supervisor, airspace_sim, aircraft_agent_N, launcher_HOST, observer, atc_view)");
}

void check_identity(const SecurityConfig& c) {
  if (!c.enabled()) return;
  const Files f = files_of(c);
  if (!fs::is_directory(f.identity_ca.parent_path().parent_path())) fail(c.keystore, "no such keystore directory");
  if (!fs::is_directory(f.cert.parent_path())) {
    fail(f.cert.parent_path(), "no identity '" + c.identity + "' in the keystore (deploy/security/make_keystore.sh)");
  }
  const X509Ptr identity_ca = read_cert(f.identity_ca);  // the root: the bundle's first certificate
  check_dates(f.identity_ca, identity_ca.get());
  bool bundle_crls = false;
  const StorePtr trusted = read_ca_bundle(f.identity_ca, bundle_crls);
  const X509Ptr permissions_ca = read_cert(f.permissions_ca);
  check_dates(f.permissions_ca, permissions_ca.get());

  const bool minted = fs::exists(f.cert.parent_path() / "minted");
  if (!fs::exists(f.cert) && !minted && c.identity.starts_with("aircraft_agent_") && fs::exists(f.permissions)) {
    fail(f.cert.parent_path(), "holds only the permissions of aircraft slot '" + c.identity +
                                   "': agents get their identity minted when the supervisor (or a launcher) starts "
                                   "them, or make the keystore with --premade-agents yes");
  }
  const X509Ptr cert = read_cert(f.cert);
  if (minted && X509_cmp_current_time(X509_get0_notAfter(cert.get())) < 0) {
    fail(f.cert, "expired: a minted agent identity lives only for its agent's run (idl/wire/agent_minting.h); "
                 "its starter mints a new one at each start");
  }
  check_dates(f.cert, cert.get());
  bool crls = bundle_crls;
  if (fs::exists(f.crl)) {
    CrlPtr crl(PEM_read_bio_X509_CRL(open_file(f.crl).get(), nullptr, nullptr, nullptr));
    if (!crl) fail(f.crl, "not a PEM certificate revocation list" + openssl_reason());
    if (X509_CRL_verify(crl.get(), X509_get0_pubkey(identity_ca.get())) != 1) {
      ERR_clear_error();
      fail(f.crl, "not signed by the CA " + f.identity_ca.string());
    }
    X509_REVOKED* entry = nullptr;
    if (X509_CRL_get0_by_cert(crl.get(), &entry, cert.get()) == 1) fail(f.cert, "revoked (listed in " + f.crl.string() + ")");
    X509_STORE_add_crl(trusted.get(), crl.get());
    crls = true;
  }
  check_chain(f.cert, cert.get(), trusted.get(), crls, f.identity_ca);

  struct stat st {};
  if (::stat(f.key.c_str(), &st) != 0) fail(f.key, "missing");
  if ((st.st_mode & (S_IRWXG | S_IRWXO)) != 0) fail(f.key, "private key readable by group or others (chmod 600)");
  KeyPtr key(PEM_read_bio_PrivateKey(open_file(f.key).get(), nullptr, nullptr, nullptr));
  if (!key) fail(f.key, "not a PEM private key (or one with a pass phrase)" + openssl_reason());
  if (X509_check_private_key(cert.get(), key.get()) != 1) {
    ERR_clear_error();
    fail(f.key, "does not belong to the certificate " + f.cert.string());
  }

  const std::string governance = verified_document(f.governance, f.permissions_ca, permissions_ca.get());
  tinyxml2::XMLDocument gdoc;
  if (gdoc.Parse(governance.c_str(), governance.size()) != tinyxml2::XML_SUCCESS) {
    fail(f.governance, std::string("not XML: ") + gdoc.ErrorStr());
  }
  const std::string permissions = verified_document(f.permissions, f.permissions_ca, permissions_ca.get());
  check_permissions(f.permissions, permissions, rfc2253_subject(cert.get()), c.identity);
}

void apply_security(const SecurityConfig& c, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  if (!c.enabled()) return;
  const Files f = files_of(c);
  auto& p = qos.properties().properties();
  const auto set = [&](const std::string& name, const std::string& value) { p.emplace_back(name, value); };
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", uri(f.identity_ca));
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(f.cert));
  set("dds.sec.auth.builtin.PKI-DH.private_key", uri(f.key));
  if (fs::exists(f.crl)) set("dds.sec.auth.builtin.PKI-DH.identity_crl", uri(f.crl));
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(f.permissions_ca));
  set("dds.sec.access.builtin.Access-Permissions.governance", uri(f.governance));
  set("dds.sec.access.builtin.Access-Permissions.permissions", uri(f.permissions));
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

}  // namespace atc::wire
