// explainEnclaveRefusal on enclaves made by deploy/security/make-ca.sh and then spoiled one way each:
// the message names the file and the reason (no DDS participant needed).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "asymov/transport/security.h"

namespace asymov::transport {
namespace {

namespace fs = std::filesystem;

class SecurityExplain : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    keystore_ = fs::temp_directory_path() / ("asymov_explain_" + std::to_string(::getpid()));
    fs::remove_all(keystore_);
    const std::string make = std::string(MAKE_CA) + " " + keystore_.string() + " ";
    const std::string commands = make + "team --workers 2 --task-workers 0 && " + make +
                                 "identity old roadmap-worker --not-before 20200101000000Z --not-after "
                                 "20210101000000Z";
    ASSERT_EQ(std::system(("(" + commands + ") > /dev/null").c_str()), 0);
  }
  static void TearDownTestSuite() { fs::remove_all(keystore_); }

  // A copy of enclave `name` to spoil.
  static fs::path copy(const std::string& name, const std::string& as) {
    const fs::path to = keystore_ / "enclaves" / as;
    fs::remove_all(to);
    fs::copy(keystore_ / "enclaves" / name, to);
    return to;
  }
  static std::string read(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  static fs::path keystore_;
};
fs::path SecurityExplain::keystore_;

TEST_F(SecurityExplain, AGoodEnclaveHasNothingToExplain) {
  EXPECT_EQ(explainEnclaveRefusal((keystore_ / "enclaves" / "roadmap-1").string()), "");
  EXPECT_TRUE(checkEnclave((keystore_ / "enclaves" / "client").string()).isOk());
}

TEST_F(SecurityExplain, ExpiredCertificateSaysItsDates) {
  const auto why = explainEnclaveRefusal((keystore_ / "enclaves" / "old").string());
  EXPECT_NE(why.find("old/cert.pem: certificate has expired"), std::string::npos) << why;
  EXPECT_NE(why.find("2021"), std::string::npos) << why;
}

TEST_F(SecurityExplain, AnotherIdentitysKeyIsNotTheCertificatesKey) {
  const auto dir = copy("roadmap-1", "wrong-key");
  fs::copy_file(keystore_ / "enclaves" / "roadmap-2" / "key.pem", dir / "key.pem",
                fs::copy_options::overwrite_existing);
  const auto why = explainEnclaveRefusal(dir.string());
  EXPECT_NE(why.find("wrong-key/key.pem: not the private key of cert.pem"), std::string::npos) << why;
}

TEST_F(SecurityExplain, EditedPermissionsDoNotVerify) {
  const auto dir = copy("roadmap-1", "edited");
  std::string p7s = read(dir / "permissions.p7s");
  const auto at = p7s.find("<default>DENY</default>");
  ASSERT_NE(at, std::string::npos);
  p7s.replace(at, 23, "<default>ALLOW</default>");
  std::ofstream(dir / "permissions.p7s") << p7s;
  const auto why = explainEnclaveRefusal(dir.string());
  EXPECT_NE(why.find("edited/permissions.p7s: its signature does not verify"), std::string::npos) << why;
}

TEST_F(SecurityExplain, AnotherIdentitysPermissionsHaveNoGrantForThisSubject) {
  const auto dir = copy("roadmap-1", "borrowed");
  fs::copy_file(keystore_ / "enclaves" / "coordinator" / "permissions.p7s", dir / "permissions.p7s",
                fs::copy_options::overwrite_existing);
  const auto why = explainEnclaveRefusal(dir.string());
  EXPECT_NE(
      why.find("borrowed/permissions.p7s: no grant for this identity's subject 'CN=roadmap-1,O=asymov'"),
      std::string::npos)
      << why;
}

TEST_F(SecurityExplain, ACertificateOfAnotherCaDoesNotVerify) {
  const fs::path other = keystore_.string() + "-other";
  ASSERT_EQ(std::system((std::string(MAKE_CA) + " " + other.string() +
                         " team --workers 1 --task-workers 0 > /dev/null")
                            .c_str()),
            0);
  const auto dir = copy("roadmap-1", "foreign");
  fs::copy_file(other / "enclaves" / "roadmap-1" / "cert.pem", dir / "cert.pem",
                fs::copy_options::overwrite_existing);
  const auto why = explainEnclaveRefusal(dir.string());
  fs::remove_all(other);
  EXPECT_NE(why.find("foreign/cert.pem: unable to get local issuer certificate"), std::string::npos) << why;
}

}  // namespace
}  // namespace asymov::transport
