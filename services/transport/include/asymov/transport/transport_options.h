// TransportOptions: which DDS domain and transport a process uses, from command-line flags or the
// environment (ASYMOV_DOMAIN_ID, ASYMOV_TRANSPORT, ASYMOV_DISCOVERY_SERVER, ASYMOV_PEERS,
// ASYMOV_PROFILES, ASYMOV_SECURITY), plus a CLI11 helper that adds --domain/--transport/
// --discovery-server/--peers/--profiles/--security to any app.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "asymov/core/status.h"

namespace CLI {
class App;
}

namespace asymov::transport {

enum class TransportMode {
  kShmUdp,              // "shm+udp" (default): shared memory on this host, UDPv4 beyond
  kUdpOnly,             // "udp-only"
  kShmOnly,             // "shm-only"
  kDiscoveryClient,     // "discovery-client": discovery through a Fast DDS discovery server
  kDiscoveryClientUdp,  // "discovery-client-udp": the same, data over UDPv4 only (no SHM)
  kStaticPeers,         // "static-peers": UDPv4 only, discovery by unicast to listed hosts (--peers)
};

// Highest domain id Fast DDS can map to UDP ports with the default port parameters.
inline constexpr std::uint32_t kMaxDomainId = 232;

struct TransportOptions {
  std::uint32_t domain_id = 0;
  TransportMode mode = TransportMode::kShmUdp;
  // "IP:PORT" of the discovery server (kDiscoveryClient only); empty = the profile's template.
  std::string discovery_server;
  // IPv4 addresses of the hosts to discover (kStaticPeers only): every host of the team.
  std::vector<std::string> peers;
  // Directory holding the XML profiles; empty = ASYMOV_PROFILES, else <prefix>/share/asymov/profiles of an
  // installed binary, else the source tree's deploy/profiles.
  std::string profiles_dir;
  // DDS Security enclave directory (security.h); empty = no security.
  std::string security_enclave;
};

// "shm+udp" | "default", "udp-only" | "udp", "shm-only" | "shm", "discovery-client" | "client",
// "discovery-client-udp" | "client-udp", "static-peers" | "peers".
StatusOr<TransportMode> parseTransportMode(std::string_view text);
std::string_view transportModeName(TransportMode mode);
StatusOr<std::uint32_t> parseDomainId(std::string_view text);

struct ServerAddress {
  std::string ip;
  std::uint16_t port = 0;
};
// "IP:PORT" (IPv4 dotted quad); "IP" alone means port 11811.
StatusOr<ServerAddress> parseServerAddress(std::string_view text);

// Values as given on the command line; unset ones fall back to the environment, then defaults.
struct TransportFlagValues {
  std::optional<std::string> domain_id;
  std::optional<std::string> transport;
  std::optional<std::string> discovery_server;
  std::optional<std::string> profiles_dir;
  std::optional<std::string> peers;     // "IP,IP,..."
  std::optional<std::string> security;  // enclave directory
};

// Adds --domain, --transport, --discovery-server, --peers, --profiles and --security to `app`, storing into
// `values`.
void addTransportFlags(CLI::App& app, TransportFlagValues& values);

using EnvLookup = std::function<const char*(const char*)>;

// Merges flags > environment (looked up through `env`, default std::getenv) > defaults and validates.
// Errors name the flag or variable and what is wrong with it.
StatusOr<TransportOptions> resolveTransportOptions(const TransportFlagValues& flags,
                                                   const EnvLookup& env = {});

// Directory the profiles are read from for these options.
std::string profilesDirectory(const TransportOptions& options);

}  // namespace asymov::transport
