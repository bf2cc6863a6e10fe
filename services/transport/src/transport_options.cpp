// Parsing and resolution of TransportOptions from flags and environment variables.
#include "asymov/transport/transport_options.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdlib>

#include "asymov/core/data_paths.h"
#include "asymov/transport/security.h"

namespace asymov::transport {
namespace {

constexpr std::uint16_t kDefaultDiscoveryPort = 11811;

bool parseUnsigned(std::string_view text, std::uint64_t& out) {
  if (text.empty()) return false;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && ptr == text.data() + text.size();
}

bool isIpv4(std::string_view ip) {
  int parts = 0;
  std::size_t start = 0;
  while (true) {
    std::size_t dot = ip.find('.', start);
    std::string_view part =
        ip.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start);
    std::uint64_t value = 0;
    if (part.size() > 3 || !parseUnsigned(part, value) || value > 255) return false;
    ++parts;
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return parts == 4;
}

// Prefixes an error from a value with where it came from ("--domain" or "ASYMOV_DOMAIN_ID").
Status fromSource(const Status& status, const std::string& source, const std::string& value) {
  return Status(status.code(), source + "='" + value + "': " + status.message());
}

}  // namespace

StatusOr<TransportMode> parseTransportMode(std::string_view text) {
  if (text == "shm+udp" || text == "default") return TransportMode::kShmUdp;
  if (text == "udp-only" || text == "udp") return TransportMode::kUdpOnly;
  if (text == "shm-only" || text == "shm") return TransportMode::kShmOnly;
  if (text == "discovery-client" || text == "client") return TransportMode::kDiscoveryClient;
  if (text == "discovery-client-udp" || text == "client-udp") return TransportMode::kDiscoveryClientUdp;
  if (text == "static-peers" || text == "peers") return TransportMode::kStaticPeers;
  return invalidArgument("unknown transport '" + std::string(text) +
                         "' (expected shm+udp, udp-only, shm-only, discovery-client, discovery-client-udp or "
                         "static-peers)");
}

std::string_view transportModeName(TransportMode mode) {
  switch (mode) {
    case TransportMode::kShmUdp:
      return "shm+udp";
    case TransportMode::kUdpOnly:
      return "udp-only";
    case TransportMode::kShmOnly:
      return "shm-only";
    case TransportMode::kDiscoveryClient:
      return "discovery-client";
    case TransportMode::kDiscoveryClientUdp:
      return "discovery-client-udp";
    case TransportMode::kStaticPeers:
      return "static-peers";
  }
  return "?";
}

StatusOr<std::uint32_t> parseDomainId(std::string_view text) {
  std::uint64_t value = 0;
  if (!parseUnsigned(text, value)) return invalidArgument("domain id is not a non-negative integer");
  if (value > kMaxDomainId) {
    return invalidArgument("domain id " + std::string(text) + " is out of range [0, " +
                           std::to_string(kMaxDomainId) + "]");
  }
  return static_cast<std::uint32_t>(value);
}

StatusOr<ServerAddress> parseServerAddress(std::string_view text) {
  ServerAddress address;
  std::size_t colon = text.rfind(':');
  std::string_view ip = colon == std::string_view::npos ? text : text.substr(0, colon);
  if (!isIpv4(ip))
    return invalidArgument("'" + std::string(ip) + "' is not an IPv4 address (expected IP:PORT)");
  address.ip = std::string(ip);
  address.port = kDefaultDiscoveryPort;
  if (colon != std::string_view::npos) {
    std::uint64_t port = 0;
    if (!parseUnsigned(text.substr(colon + 1), port) || port == 0 || port > 65535) {
      return invalidArgument("'" + std::string(text.substr(colon + 1)) + "' is not a port in [1, 65535]");
    }
    address.port = static_cast<std::uint16_t>(port);
  }
  return address;
}

void addTransportFlags(CLI::App& app, TransportFlagValues& values) {
  app.add_option_function<std::string>(
         "--domain", [&values](const std::string& v) { values.domain_id = v; },
         "DDS domain id [0, 232] (env ASYMOV_DOMAIN_ID, else ROS_DOMAIN_ID, default 0)")
      ->group("Transport");
  app.add_option_function<std::string>(
         "--transport", [&values](const std::string& v) { values.transport = v; },
         "shm+udp (default) | udp-only | shm-only | discovery-client | discovery-client-udp | static-peers "
         "(env ASYMOV_TRANSPORT)")
      ->group("Transport");
  app.add_option_function<std::string>(
         "--discovery-server", [&values](const std::string& v) { values.discovery_server = v; },
         "IP:PORT of a Fast DDS discovery server; implies discovery-client (env ASYMOV_DISCOVERY_SERVER)")
      ->group("Transport");
  app.add_option_function<std::string>(
         "--peers", [&values](const std::string& v) { values.peers = v; },
         "comma-separated IPv4 addresses of every host of the team; implies static-peers (env ASYMOV_PEERS)")
      ->group("Transport");
  app.add_option_function<std::string>(
         "--profiles", [&values](const std::string& v) { values.profiles_dir = v; },
         "directory of the XML QoS profiles (env ASYMOV_PROFILES)")
      ->group("Transport");
  app.add_option_function<std::string>(
         "--security", [&values](const std::string& v) { values.security = v; },
         "DDS Security enclave directory (deploy/security/make-ca.sh; docs/security.md): authenticated, "
         "access-controlled and encrypted participants only (env ASYMOV_SECURITY)")
      ->group("Transport");
}

StatusOr<TransportOptions> resolveTransportOptions(const TransportFlagValues& flags, const EnvLookup& env) {
  auto lookup = [&env](const char* name) -> std::optional<std::string> {
    const char* value = env ? env(name) : std::getenv(name);
    if (value == nullptr || *value == '\0') return std::nullopt;
    return std::string(value);
  };
  // Picks the flag if given, else the environment variable; records where the value came from.
  auto pick = [&](const std::optional<std::string>& flag, const char* flag_name,
                  const char* env_name) -> std::optional<std::pair<std::string, std::string>> {
    if (flag) return std::make_pair(*flag, std::string(flag_name));
    if (auto value = lookup(env_name)) return std::make_pair(*value, std::string(env_name));
    return std::nullopt;
  };

  TransportOptions options;
  auto domain = pick(flags.domain_id, "--domain", "ASYMOV_DOMAIN_ID");
  // ROS 2's variable, so that asymov joins the ROS 2 system it is run in (ours wins when both are set).
  if (!domain) {
    if (auto ros = lookup("ROS_DOMAIN_ID")) domain = std::make_pair(*ros, std::string("ROS_DOMAIN_ID"));
  }
  if (domain) {
    auto id = parseDomainId(domain->first);
    if (!id.isOk()) return fromSource(id.status(), domain->second, domain->first);
    options.domain_id = *id;
  }
  bool mode_given = false;
  if (auto mode = pick(flags.transport, "--transport", "ASYMOV_TRANSPORT")) {
    auto parsed = parseTransportMode(mode->first);
    if (!parsed.isOk()) return fromSource(parsed.status(), mode->second, mode->first);
    options.mode = *parsed;
    mode_given = true;
  }
  auto server = pick(flags.discovery_server, "--discovery-server", "ASYMOV_DISCOVERY_SERVER");
  if (!server) {
    // ROS 2's variable: "IP:PORT;IP:PORT" where the position is the server id; asymov uses server 0.
    if (auto ros = lookup("ROS_DISCOVERY_SERVER")) {
      std::string first = ros->substr(0, ros->find(';'));
      if (!first.empty()) server = std::make_pair(first, std::string("ROS_DISCOVERY_SERVER"));
    }
  }
  if (server) {
    auto parsed = parseServerAddress(server->first);
    if (!parsed.isOk()) return fromSource(parsed.status(), server->second, server->first);
    if (mode_given && options.mode != TransportMode::kDiscoveryClient &&
        options.mode != TransportMode::kDiscoveryClientUdp) {
      return invalidArgument(server->second + "='" + server->first +
                             "' needs transport discovery-client or discovery-client-udp, not " +
                             std::string(transportModeName(options.mode)));
    }
    if (!mode_given) options.mode = TransportMode::kDiscoveryClient;
    options.discovery_server = parsed->ip + ":" + std::to_string(parsed->port);
  }
  if (auto peers = pick(flags.peers, "--peers", "ASYMOV_PEERS")) {
    if (mode_given && options.mode != TransportMode::kStaticPeers) {
      return invalidArgument(peers->second + "='" + peers->first + "' needs transport static-peers, not " +
                             std::string(transportModeName(options.mode)));
    }
    options.mode = TransportMode::kStaticPeers;
    std::string_view rest = peers->first;
    while (!rest.empty()) {
      std::size_t comma = rest.find(',');
      std::string_view item = rest.substr(0, comma);
      if (!isIpv4(item)) {
        return invalidArgument(peers->second + "='" + peers->first + "': '" + std::string(item) +
                               "' is not an IPv4 address");
      }
      options.peers.emplace_back(item);
      rest = comma == std::string_view::npos ? std::string_view{} : rest.substr(comma + 1);
    }
  }
  if (options.mode == TransportMode::kStaticPeers && options.peers.empty()) {
    return invalidArgument("transport static-peers needs --peers IP,IP,... (or ASYMOV_PEERS)");
  }
  if (auto dir = pick(flags.profiles_dir, "--profiles", "ASYMOV_PROFILES")) options.profiles_dir = dir->first;
  if (auto enclave = pick(flags.security, "--security", "ASYMOV_SECURITY")) {
    options.security_enclave = enclave->first;
    if (Status s = checkEnclave(enclave->first); !s.isOk()) return s;
  }
  return options;
}

std::string profilesDirectory(const TransportOptions& options) {
  if (!options.profiles_dir.empty()) return options.profiles_dir;
  const char* env = std::getenv("ASYMOV_PROFILES");
  if (env != nullptr && *env != '\0') return env;
  return installedDataDirectory("profiles", ASYMOV_PROFILES_DIR);
}

}  // namespace asymov::transport
