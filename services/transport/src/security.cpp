// DDS Security: enclave checks, the builtin plugins' participant properties, and a Fast DDS log
// consumer that keeps the security plugins' messages for error reports.
#include "asymov/transport/security.h"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <unistd.h>

#include <ctime>
#include <deque>
#include <fastdds/dds/log/Log.hpp>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include "asymov/core/exit_codes.h"

namespace asymov::transport {
namespace {

namespace fs = std::filesystem;
using eprosima::fastdds::dds::Log;

struct SecurityLogStore {
  std::mutex mutex;
  std::deque<std::string> messages;
};

SecurityLogStore& store() {
  static SecurityLogStore s;
  return s;
}

class SecurityLogConsumer : public eprosima::fastdds::dds::LogConsumer {
 public:
  void Consume(const Log::Entry& entry) override {
    if (entry.kind == Log::Kind::Info || entry.message.empty()) return;
    const std::string category = entry.context.category == nullptr ? "" : entry.context.category;
    if (category.rfind("SECURITY", 0) != 0) return;
    auto& s = store();
    std::lock_guard lock(s.mutex);
    s.messages.push_back(entry.message);
    while (s.messages.size() > 8) s.messages.pop_front();
  }
};

std::string fileUri(const fs::path& path) {
  return "file://" + fs::absolute(path).lexically_normal().string();
}

template <typename T, void (*Free)(T*)>
struct Owned {
  T* p = nullptr;
  explicit Owned(T* v) : p(v) {}
  ~Owned() {
    if (p != nullptr) Free(p);
  }
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  explicit operator bool() const { return p != nullptr; }
};
void freeBio(BIO* b) { BIO_free(b); }
using Bio = Owned<BIO, freeBio>;
using Cert = Owned<X509, X509_free>;
using Key = Owned<EVP_PKEY, EVP_PKEY_free>;
using Store = Owned<X509_STORE, X509_STORE_free>;
using StoreContext = Owned<X509_STORE_CTX, X509_STORE_CTX_free>;
using Pkcs7 = Owned<PKCS7, PKCS7_free>;

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

X509* readCert(const fs::path& file) {
  Bio bio(BIO_new_file(file.c_str(), "r"));
  return bio ? PEM_read_bio_X509(bio.p, nullptr, nullptr, nullptr) : nullptr;
}

std::string asn1Time(const ASN1_TIME* t) {
  Bio bio(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(bio.p, t);
  char* data = nullptr;
  long n = BIO_get_mem_data(bio.p, &data);
  return std::string(data, static_cast<std::size_t>(n));
}

std::string subjectOf(X509* cert) {
  Bio bio(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(bio.p, X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  long n = BIO_get_mem_data(bio.p, &data);
  return std::string(data, static_cast<std::size_t>(n));
}

// The S/MIME document `file` verifies against the CA certificate `ca`; else why not.
std::string verifySigned(const fs::path& file, X509* ca) {
  Bio in(BIO_new_file(file.c_str(), "r"));
  BIO* content = nullptr;
  Pkcs7 p7(in ? SMIME_read_PKCS7(in.p, &content) : nullptr);
  Bio content_owner(content);
  if (!p7) return file.string() + ": not an S/MIME signed document";
  Store store(X509_STORE_new());
  X509_STORE_add_cert(store.p, ca);
  Bio out(BIO_new(BIO_s_mem()));
  ERR_clear_error();
  if (PKCS7_verify(p7.p, nullptr, store.p, content, out.p, PKCS7_TEXT) != 1) {
    return file.string() +
           ": its signature does not verify against permissions_ca.cert.pem (edited after it was signed, or "
           "signed by another CA)";
  }
  return {};
}

// "YYYY-MM-DDTHH:MM:SS" as UTC seconds; -1 when malformed.
long long isoSeconds(const std::string& text) {
  std::tm tm{};
  if (::strptime(text.c_str(), "%Y-%m-%dT%H:%M:%S", &tm) == nullptr) return -1;
  return static_cast<long long>(::timegm(&tm));
}

std::string between(const std::string& text, const std::string& open, const std::string& close,
                    std::size_t from = 0) {
  const auto a = text.find(open, from);
  if (a == std::string::npos) return {};
  const auto b = text.find(close, a + open.size());
  if (b == std::string::npos) return {};
  return text.substr(a + open.size(), b - a - open.size());
}

}  // namespace

std::string explainEnclaveRefusal(const std::string& enclave_dir) {
  const fs::path dir(enclave_dir);
  Cert identity_ca(readCert(dir / "identity_ca.cert.pem"));
  if (!identity_ca) return (dir / "identity_ca.cert.pem").string() + ": not a PEM certificate";
  Cert cert(readCert(dir / "cert.pem"));
  if (!cert) return (dir / "cert.pem").string() + ": not a PEM certificate";
  {
    Store store(X509_STORE_new());
    X509_STORE_add_cert(store.p, identity_ca.p);
    StoreContext context(X509_STORE_CTX_new());
    X509_STORE_CTX_init(context.p, store.p, cert.p, nullptr);
    if (X509_verify_cert(context.p) != 1) {
      const int error = X509_STORE_CTX_get_error(context.p);
      std::string why = X509_verify_cert_error_string(error);
      if (error == X509_V_ERR_CERT_HAS_EXPIRED || error == X509_V_ERR_CERT_NOT_YET_VALID) {
        why += " (valid from " + asn1Time(X509_get0_notBefore(cert.p)) + " until " +
               asn1Time(X509_get0_notAfter(cert.p)) + ")";
      }
      return (dir / "cert.pem").string() + ": " + why + " — checked against identity_ca.cert.pem";
    }
  }
  {
    Bio bio(BIO_new_file((dir / "key.pem").c_str(), "r"));
    Key key(bio ? PEM_read_bio_PrivateKey(bio.p, nullptr, nullptr, nullptr) : nullptr);
    if (!key) return (dir / "key.pem").string() + ": not a PEM private key (or encrypted with a passphrase)";
    if (X509_check_private_key(cert.p, key.p) != 1) {
      return (dir / "key.pem").string() + ": not the private key of cert.pem";
    }
  }
  Cert permissions_ca(readCert(dir / "permissions_ca.cert.pem"));
  if (!permissions_ca) return (dir / "permissions_ca.cert.pem").string() + ": not a PEM certificate";
  for (const char* name : {"governance.p7s", "permissions.p7s"}) {
    if (auto why = verifySigned(dir / name, permissions_ca.p); !why.empty()) return why;
  }
  // The grant of this identity: its subject and its validity.
  const std::string permissions = readText(dir / "permissions.p7s");
  const std::string subject = subjectOf(cert.p);
  for (std::size_t at = permissions.find("<grant"); at != std::string::npos;
       at = permissions.find("<grant", at + 1)) {
    if (between(permissions, "<subject_name>", "</subject_name>", at) != subject) continue;
    const std::string from = between(permissions, "<not_before>", "</not_before>", at);
    const std::string until = between(permissions, "<not_after>", "</not_after>", at);
    const long long now = static_cast<long long>(std::time(nullptr));
    const long long a = isoSeconds(from), b = isoSeconds(until);
    if (a >= 0 && b >= 0 && (now < a || now > b)) {
      return (dir / "permissions.p7s").string() + ": the grant of " + subject + " is valid from " + from +
             " until " + until + " (UTC), not now";
    }
    return {};
  }
  return (dir / "permissions.p7s").string() + ": no grant for this identity's subject '" + subject +
         "' (the permissions of another identity?)";
}

Status checkEnclave(const std::string& enclave_dir) {
  std::error_code ec;
  if (!fs::is_directory(enclave_dir, ec)) {
    return notFound("--security " + enclave_dir +
                    ": no such enclave directory (create one with deploy/security/make-ca.sh KEYSTORE "
                    "identity NAME ROLE; docs/security.md)");
  }
  for (const char* name : kEnclaveFiles) {
    const fs::path file = fs::path(enclave_dir) / name;
    if (!fs::is_regular_file(file, ec)) {
      return notFound(file.string() + ": missing from the enclave (an enclave holds " +
                      "identity_ca.cert.pem, cert.pem, key.pem, permissions_ca.cert.pem, governance.p7s " +
                      "and permissions.p7s; docs/security.md)");
    }
    if (::access(file.c_str(), R_OK) != 0) {
      return failedPrecondition(file.string() + ": not readable by this process (user " +
                                std::to_string(::getuid()) + ")");
    }
  }
  return Status::ok();
}

void applySecurity(const std::string& enclave_dir, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  const fs::path dir(enclave_dir);
  auto& p = qos.properties().properties();
  auto set = [&p](const std::string& name, const std::string& value) { p.emplace_back(name, value); };
  set("dds.sec.auth.plugin", "builtin.PKI-DH");
  set("dds.sec.auth.builtin.PKI-DH.identity_ca", fileUri(dir / "identity_ca.cert.pem"));
  set("dds.sec.auth.builtin.PKI-DH.identity_certificate", fileUri(dir / "cert.pem"));
  set("dds.sec.auth.builtin.PKI-DH.private_key", fileUri(dir / "key.pem"));
  set("dds.sec.access.plugin", "builtin.Access-Permissions");
  set("dds.sec.access.builtin.Access-Permissions.permissions_ca", fileUri(dir / "permissions_ca.cert.pem"));
  set("dds.sec.access.builtin.Access-Permissions.governance", fileUri(dir / "governance.p7s"));
  set("dds.sec.access.builtin.Access-Permissions.permissions", fileUri(dir / "permissions.p7s"));
  set("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
}

void captureSecurityLog() {
  static std::once_flag once;
  std::call_once(once, [] { Log::RegisterConsumer(std::make_unique<SecurityLogConsumer>()); });
}

std::vector<std::string> takeSecurityLog() {
  Log::Flush();
  auto& s = store();
  std::lock_guard lock(s.mutex);
  std::vector<std::string> out(s.messages.begin(), s.messages.end());
  s.messages.clear();
  return out;
}

std::string securityLogSuffix() {
  auto messages = takeSecurityLog();
  if (messages.empty()) return {};
  std::string out = "; DDS Security said: ";
  for (std::size_t i = 0; i < messages.size(); ++i) out += (i ? "; " : "") + messages[i];
  return out;
}

int joinFailureExitCode(const Status& status) {
  switch (status.code()) {
    case StatusCode::kNotFound:
    case StatusCode::kFailedPrecondition:
    case StatusCode::kPermissionDenied:
    case StatusCode::kInvalidArgument:
      return kExitInputError;
    default:
      return kExitUnavailable;
  }
}

}  // namespace asymov::transport
