// DDS Security for asymov participants: an enclave directory (SROS2 layout, written by
// deploy/security/make-ca.sh) turns on Fast DDS's builtin plugins — PKI-DH authentication,
// Access-Permissions access control (signed governance + permissions) and AES-GCM-GMAC encryption.
// See docs/security.md.
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <string>
#include <vector>

#include "asymov/core/status.h"

namespace asymov::transport {

// The files of an enclave, as make-ca.sh writes them (and SROS2 keystores hold them).
inline constexpr const char* kEnclaveFiles[] = {
    "identity_ca.cert.pem",    "cert.pem",       "key.pem",
    "permissions_ca.cert.pem", "governance.p7s", "permissions.p7s"};

// Checks that `enclave_dir` holds every file of an enclave, readable by this process; the error
// names the missing or unreadable file.
Status checkEnclave(const std::string& enclave_dir);

// Why DDS Security would refuse the enclave, found with OpenSSL: a certificate that does not verify
// against the identity CA (expired, not yet valid, another CA's), a key that is not the
// certificate's, a governance or permissions document whose signature does not verify (edited
// after signing), no grant for the certificate's subject or a grant not valid now. Names the file.
// "" when none of these is the reason. Called after Fast DDS refused, to say why (its own log
// often does not).
std::string explainEnclaveRefusal(const std::string& enclave_dir);

// Sets the participant properties that load the builtin security plugins with the enclave's files.
void applySecurity(const std::string& enclave_dir, eprosima::fastdds::dds::DomainParticipantQos& qos);

// Starts keeping Fast DDS's security log messages (errors and warnings of the SECURITY* categories)
// so that a refusal can say why. Idempotent.
void captureSecurityLog();
// The security messages Fast DDS logged since the last call (flushes its log first), oldest first,
// at most the last 8.
std::vector<std::string> takeSecurityLog();
// "; DDS Security said: A; B" from takeSecurityLog(), or "" when it said nothing.
std::string securityLogSuffix();

// The exit code for a failure to join DDS or create an endpoint: kExitInputError when it is the
// configuration's fault (a missing profile or enclave file, an enclave DDS Security refused,
// permissions that do not grant a topic), kExitUnavailable otherwise.
int joinFailureExitCode(const Status& status);

}  // namespace asymov::transport
