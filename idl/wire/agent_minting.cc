#include "idl/wire/agent_minting.h"

#include <fcntl.h>
#include <openssl/bio.h>
#include <openssl/bn.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/rand.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>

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
using ossl::ExtPtr;
using ossl::BnPtr;
std::string openssl_reason() { return ossl::last_error(); }

BioPtr open_for_reading(const fs::path& file) {
  BioPtr bio(BIO_new_file(file.c_str(), "r"));
  if (!bio) fail(file, "missing or unreadable" + openssl_reason());
  return bio;
}

std::string pem_of(const std::function<int(BIO*)>& write, const fs::path& what) {
  BioPtr out(BIO_new(BIO_s_mem()));
  if (!out || write(out.get()) != 1) fail(what, "cannot be encoded" + openssl_reason());
  char* data = nullptr;
  const long n = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(n));
}

/// Writes a new file with `mode` (never through a symlink, never over one).
void write_new_file(const fs::path& file, const std::string& text, mode_t mode) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode);
  if (fd < 0) fail(file, std::string("cannot be created: ") + std::strerror(errno));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int e = errno;
      ::close(fd);
      fail(file, std::string("cannot be written: ") + std::strerror(e));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, mode) != 0 || ::close(fd) != 0) fail(file, std::string("cannot be written: ") + std::strerror(errno));
}

void make_private_dir(const fs::path& dir) {
  if (::mkdir(dir.c_str(), 0700) != 0) fail(dir, std::string("cannot be created: ") + std::strerror(errno));
}

void add_extension(X509* cert, X509V3_CTX* ctx, int nid, const std::string& value) {
  ExtPtr ext(X509V3_EXT_conf_nid(nullptr, ctx, nid, value.c_str()));
  if (!ext || X509_add_ext(cert, ext.get(), -1) != 1) {
    throw WireError("security: cannot add the X.509 extension " + std::string(OBJ_nid2sn(nid)) + "=" + value +
                    openssl_reason());
  }
}

/// The directory name of one agent start: "r<run>_a<aircraft>_i<incarnation>".
std::string start_dir_name(const AgentStart& s) {
  return "r" + std::to_string(s.run_id) + "_a" + std::to_string(s.aircraft) + "_i" + std::to_string(s.incarnation);
}

bool parse_start_dir_name(const std::string& name, AgentStart& s) {
  unsigned long long run = 0;
  unsigned aircraft = 0, incarnation = 0;
  char tail = 0;
  if (std::sscanf(name.c_str(), "r%llu_a%u_i%u%c", &run, &aircraft, &incarnation, &tail) != 3) return false;
  s = {aircraft, run, incarnation};
  return true;
}

}  // namespace

struct AgentMinter::Ca {
  fs::path cert_file;
  X509Ptr cert;
  KeyPtr key;
};

AgentMinter::AgentMinter(std::string keystore, std::string minter, fs::path dir, std::chrono::seconds lifetime)
    : keystore_(std::move(keystore)), minter_(std::move(minter)), dir_(std::move(dir)), lifetime_(lifetime) {
  if (keystore_.empty()) return;
  const fs::path enclave = fs::absolute(keystore_) / "enclaves" / minter_;
  const fs::path cert_file = enclave / "minting_ca.cert.pem";
  const fs::path key_file = enclave / "minting_ca.key.pem";
  if (!fs::exists(cert_file) && !fs::exists(key_file)) return;  // a keystore without minting: pre-made agents
  ca_ = std::make_unique<Ca>();
  try {
    ca_->cert_file = cert_file;
    if (lifetime_.count() <= 0) throw WireError("security: agent identity lifetime must be positive");
    ca_->cert.reset(PEM_read_bio_X509(open_for_reading(cert_file).get(), nullptr, nullptr, nullptr));
    if (!ca_->cert) fail(cert_file, "not a PEM X.509 certificate" + openssl_reason());
    if (X509_cmp_current_time(X509_get0_notAfter(ca_->cert.get())) < 0) {
      fail(cert_file, "the minting CA expired: make a new one (deploy/security/README.md, rotate)");
    }
    struct stat st {};
    if (::stat(key_file.c_str(), &st) != 0) fail(key_file, "missing");
    if ((st.st_mode & (S_IRWXG | S_IRWXO)) != 0) fail(key_file, "private key readable by group or others (chmod 600)");
    ca_->key.reset(PEM_read_bio_PrivateKey(open_for_reading(key_file).get(), nullptr, nullptr, nullptr));
    if (!ca_->key) fail(key_file, "not a PEM private key (or one with a pass phrase)" + openssl_reason());
    if (X509_check_private_key(ca_->cert.get(), ca_->key.get()) != 1) {
      ERR_clear_error();
      fail(key_file, "does not belong to the certificate " + cert_file.string());
    }
    std::error_code ec;
    fs::remove_all(dir_, ec);  // what a previous minter here left (a killed run): its own files only
    if (!dir_.parent_path().empty()) fs::create_directories(dir_.parent_path());
    make_private_dir(dir_);
    made_dir_ = true;
  } catch (const std::exception& e) {
    error_ = e.what();  // said by the first mint(): it is where a caller handles a failed agent start
  }
}

AgentMinter::~AgentMinter() {
  if (!made_dir_) return;
  std::error_code ec;
  fs::remove_all(dir_, ec);
}

// An earlier incarnation of the same aircraft in the same run has ended (a
// new one starts only then). Another run's identity goes once its agent has
// read its key, or after kUnreadKeyKept if it never did (it never started):
// a launcher serves several runs at once, whose agents may be starting now.
void AgentMinter::forget_earlier(const AgentStart& start) {
  constexpr auto kUnreadKeyKept = std::chrono::minutes(1);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_, ec)) {
    AgentStart old;
    if (!parse_start_dir_name(entry.path().filename().string(), old)) continue;
    bool done = old.run_id == start.run_id && old.aircraft == start.aircraft;
    if (old.run_id != start.run_id) {
      const fs::path key = entry.path() / "enclaves" / agent_identity(old.aircraft) / "key.pem";
      std::error_code missing;
      const auto written = fs::last_write_time(key, missing);
      done = missing || fs::file_time_type::clock::now() - written > kUnreadKeyKept;
    }
    if (done) fs::remove_all(entry.path(), ec);
  }
}

std::string AgentMinter::mint(const AgentStart& start, std::chrono::system_clock::time_point now) {
  if (!ca_) throw WireError("security: no minting CA for " + minter_ + " in " + keystore_);
  if (!error_.empty()) throw WireError(error_);
  const std::string identity = agent_identity(start.aircraft);
  const fs::path root = fs::absolute(keystore_);
  const fs::path slot_permissions = root / "enclaves" / identity / "permissions.p7s";
  if (!fs::exists(slot_permissions)) {
    fail(slot_permissions, "missing: the keystore has no aircraft slot " + std::to_string(start.aircraft) +
                               " (make it with --aircraft above " + std::to_string(start.aircraft) +
                               ", deploy/security/make_keystore.sh)");
  }
  forget_earlier(start);

  // The key and the certificate.
  KeyPtr key(EVP_EC_gen("P-256"));
  if (!key) throw WireError("security: cannot make a P-256 key" + openssl_reason());
  X509Ptr cert(X509_new());
  unsigned char serial_bytes[8];
  if (RAND_bytes(serial_bytes, sizeof serial_bytes) != 1) throw WireError("security: no random bytes" + openssl_reason());
  serial_bytes[0] &= 0x7F;  // a positive serial
  BnPtr serial(BN_bin2bn(serial_bytes, sizeof serial_bytes, nullptr));
  const std::time_t t = std::chrono::system_clock::to_time_t(now);
  X509_NAME* subject = X509_get_subject_name(cert.get());
  const auto add_rdn = [&](const char* field, const std::string& value) {
    X509_NAME_add_entry_by_txt(subject, field, MBSTRING_ASC, reinterpret_cast<const unsigned char*>(value.c_str()), -1,
                               -1, 0);
  };
  add_rdn("O", "atc-doda");
  add_rdn("OU", "agents");
  add_rdn("CN", identity);
  if (X509_set_version(cert.get(), X509_VERSION_3) != 1 || !serial ||
      BN_to_ASN1_INTEGER(serial.get(), X509_get_serialNumber(cert.get())) == nullptr ||
      X509_set_issuer_name(cert.get(), X509_get_subject_name(ca_->cert.get())) != 1 ||
      ASN1_TIME_set(X509_getm_notBefore(cert.get()), t - kAgentIdentityBackdate.count()) == nullptr ||
      ASN1_TIME_set(X509_getm_notAfter(cert.get()), t + lifetime_.count()) == nullptr ||
      X509_set_pubkey(cert.get(), key.get()) != 1) {
    throw WireError("security: cannot fill the agent certificate" + openssl_reason());
  }
  X509V3_CTX ctx;
  X509V3_set_ctx(&ctx, ca_->cert.get(), cert.get(), nullptr, nullptr, 0);
  const std::string uri = "urn:atc-doda:agent:aircraft=" + std::to_string(start.aircraft) +
                          ":run=" + std::to_string(start.run_id) + ":incarnation=" + std::to_string(start.incarnation) +
                          ":minter=" + minter_;
  add_extension(cert.get(), &ctx, NID_basic_constraints, "critical,CA:FALSE");
  add_extension(cert.get(), &ctx, NID_key_usage, "critical,digitalSignature");
  add_extension(cert.get(), &ctx, NID_subject_key_identifier, "hash");
  add_extension(cert.get(), &ctx, NID_authority_key_identifier, "keyid");
  add_extension(cert.get(), &ctx, NID_subject_alt_name, "URI:" + uri);
  if (X509_sign(cert.get(), ca_->key.get(), EVP_sha256()) <= 0) {
    fail(ca_->cert_file, "cannot sign the agent certificate" + openssl_reason());
  }

  // The agent's keystore.
  const fs::path out = dir_ / start_dir_name(start);
  std::error_code ec;
  fs::remove_all(out, ec);
  make_private_dir(out);
  make_private_dir(out / "enclaves");
  const fs::path enclave = out / "enclaves" / identity;
  make_private_dir(enclave);
  fs::create_directory_symlink(root / "public", out / "public");
  fs::create_symlink(slot_permissions, enclave / "permissions.p7s");
  write_new_file(enclave / "key.pem",
                 pem_of([&](BIO* b) { return PEM_write_bio_PrivateKey(b, key.get(), nullptr, nullptr, 0, nullptr, nullptr); },
                        enclave / "key.pem"),
                 0600);
  write_new_file(enclave / "cert.pem", pem_of([&](BIO* b) { return PEM_write_bio_X509(b, cert.get()); }, enclave / "cert.pem"),
                 0644);
  write_new_file(enclave / kMintedMarker, uri + "\n", 0644);
  return out.string();
}

void AgentMinter::use_for_agent(std::vector<std::string>& argv, const AgentStart& start) {
  if (!ca_) return;
  for (std::size_t i = 0; i + 1 < argv.size(); ++i) {
    if (argv[i] == "--secure") argv[i + 1] = mint(start);
  }
}

void release_minted_key(const SecurityConfig& c) {
  if (!c.enabled()) return;
  const fs::path enclave = fs::absolute(c.keystore) / "enclaves" / c.identity;
  std::error_code ec;
  if (fs::exists(enclave / kMintedMarker, ec)) fs::remove(enclave / "key.pem", ec);
}

}  // namespace atc::wire
