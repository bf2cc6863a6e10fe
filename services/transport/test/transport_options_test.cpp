// Unit tests of transport option parsing: modes, domain ids, server addresses, flags vs environment.
#include "asymov/transport/transport_options.h"

#include <asymov/idl/common.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <map>

#include "asymov/core/exit_codes.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/rpc_types.h"
#include "asymov/transport/security.h"

namespace asymov::transport {
namespace {

EnvLookup fakeEnv(std::map<std::string, std::string> vars) {
  auto shared = std::make_shared<std::map<std::string, std::string>>(std::move(vars));
  return [shared](const char* name) -> const char* {
    auto it = shared->find(name);
    return it == shared->end() ? nullptr : it->second.c_str();
  };
}

TEST(TransportOptions, ParsesModesAndAliases) {
  EXPECT_EQ(*parseTransportMode("shm+udp"), TransportMode::kShmUdp);
  EXPECT_EQ(*parseTransportMode("udp-only"), TransportMode::kUdpOnly);
  EXPECT_EQ(*parseTransportMode("udp"), TransportMode::kUdpOnly);
  EXPECT_EQ(*parseTransportMode("shm-only"), TransportMode::kShmOnly);
  EXPECT_EQ(*parseTransportMode("discovery-client"), TransportMode::kDiscoveryClient);
  auto bad = parseTransportMode("tcp");
  ASSERT_FALSE(bad.isOk());
  EXPECT_EQ(bad.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(bad.status().message().find("tcp"), std::string::npos);
  for (auto mode :
       {TransportMode::kShmUdp, TransportMode::kUdpOnly, TransportMode::kShmOnly,
        TransportMode::kDiscoveryClient, TransportMode::kDiscoveryClientUdp, TransportMode::kStaticPeers}) {
    EXPECT_EQ(*parseTransportMode(transportModeName(mode)), mode);
  }
}

TEST(TransportOptions, DomainIdRange) {
  EXPECT_EQ(*parseDomainId("0"), 0u);
  EXPECT_EQ(*parseDomainId("232"), 232u);
  EXPECT_FALSE(parseDomainId("233").isOk());
  EXPECT_FALSE(parseDomainId("-1").isOk());
  EXPECT_FALSE(parseDomainId("7x").isOk());
  EXPECT_FALSE(parseDomainId("").isOk());
}

TEST(TransportOptions, ServerAddress) {
  auto a = parseServerAddress("10.0.0.5:11900");
  ASSERT_TRUE(a.isOk());
  EXPECT_EQ(a->ip, "10.0.0.5");
  EXPECT_EQ(a->port, 11900);
  EXPECT_EQ(parseServerAddress("127.0.0.1")->port, 11811);
  EXPECT_FALSE(parseServerAddress("300.0.0.1:1").isOk());
  EXPECT_FALSE(parseServerAddress("1.2.3:1").isOk());
  EXPECT_FALSE(parseServerAddress("1.2.3.4:0").isOk());
  EXPECT_FALSE(parseServerAddress("1.2.3.4:70000").isOk());
  EXPECT_FALSE(parseServerAddress("host:1").isOk());
}

TEST(TransportOptions, DefaultsWithoutFlagsOrEnvironment) {
  auto options = resolveTransportOptions({}, fakeEnv({}));
  ASSERT_TRUE(options.isOk()) << options.status().toString();
  EXPECT_EQ(options->domain_id, 0u);
  EXPECT_EQ(options->mode, TransportMode::kShmUdp);
  EXPECT_TRUE(options->discovery_server.empty());
}

TEST(TransportOptions, EnvironmentIsUsedAndFlagsWin) {
  auto env =
      fakeEnv({{"ASYMOV_DOMAIN_ID", "17"}, {"ASYMOV_TRANSPORT", "udp-only"}, {"ASYMOV_PROFILES", "/p"}});
  auto from_env = resolveTransportOptions({}, env);
  ASSERT_TRUE(from_env.isOk());
  EXPECT_EQ(from_env->domain_id, 17u);
  EXPECT_EQ(from_env->mode, TransportMode::kUdpOnly);
  EXPECT_EQ(from_env->profiles_dir, "/p");

  TransportFlagValues flags;
  flags.domain_id = "42";
  flags.transport = "shm-only";
  auto from_flags = resolveTransportOptions(flags, env);
  ASSERT_TRUE(from_flags.isOk());
  EXPECT_EQ(from_flags->domain_id, 42u);
  EXPECT_EQ(from_flags->mode, TransportMode::kShmOnly);
}

TEST(TransportOptions, ErrorsNameTheirSource) {
  auto bad_env = resolveTransportOptions({}, fakeEnv({{"ASYMOV_DOMAIN_ID", "abc"}}));
  ASSERT_FALSE(bad_env.isOk());
  EXPECT_NE(bad_env.status().message().find("ASYMOV_DOMAIN_ID='abc'"), std::string::npos)
      << bad_env.status().message();
  TransportFlagValues flags;
  flags.transport = "carrier-pigeon";
  auto bad_flag = resolveTransportOptions(flags, fakeEnv({}));
  ASSERT_FALSE(bad_flag.isOk());
  EXPECT_NE(bad_flag.status().message().find("--transport='carrier-pigeon'"), std::string::npos);
}

TEST(TransportOptions, DiscoveryServerImpliesClientMode) {
  auto options = resolveTransportOptions({}, fakeEnv({{"ASYMOV_DISCOVERY_SERVER", "127.0.0.1:12000"}}));
  ASSERT_TRUE(options.isOk());
  EXPECT_EQ(options->mode, TransportMode::kDiscoveryClient);
  EXPECT_EQ(options->discovery_server, "127.0.0.1:12000");
  TransportFlagValues conflicting;
  conflicting.transport = "udp-only";
  conflicting.discovery_server = "127.0.0.1";
  EXPECT_FALSE(resolveTransportOptions(conflicting, fakeEnv({})).isOk());
}

TEST(TransportOptions, RosDiscoveryServerIsHonouredAfterOurs) {
  auto ros =
      resolveTransportOptions({}, fakeEnv({{"ROS_DISCOVERY_SERVER", "10.1.2.3:11888;10.1.2.4:11811"}}));
  ASSERT_TRUE(ros.isOk()) << ros.status().toString();
  EXPECT_EQ(ros->mode, TransportMode::kDiscoveryClient);
  EXPECT_EQ(ros->discovery_server, "10.1.2.3:11888");
  auto ours = resolveTransportOptions({}, fakeEnv({{"ROS_DISCOVERY_SERVER", "10.1.2.3:11888"},
                                                   {"ASYMOV_DISCOVERY_SERVER", "10.9.9.9:12000"}}));
  ASSERT_TRUE(ours.isOk());
  EXPECT_EQ(ours->discovery_server, "10.9.9.9:12000");
}

TEST(TransportOptions, PeersImplyStaticPeersAndAreChecked) {
  auto options = resolveTransportOptions({}, fakeEnv({{"ASYMOV_PEERS", "10.0.0.1,10.0.0.2"}}));
  ASSERT_TRUE(options.isOk()) << options.status().toString();
  EXPECT_EQ(options->mode, TransportMode::kStaticPeers);
  EXPECT_EQ(options->peers, (std::vector<std::string>{"10.0.0.1", "10.0.0.2"}));
  auto bad = resolveTransportOptions({}, fakeEnv({{"ASYMOV_PEERS", "10.0.0.1,host-b"}}));
  ASSERT_FALSE(bad.isOk());
  EXPECT_NE(bad.status().message().find("ASYMOV_PEERS"), std::string::npos);
  EXPECT_NE(bad.status().message().find("host-b"), std::string::npos);
  TransportFlagValues without;
  without.transport = "static-peers";
  EXPECT_FALSE(resolveTransportOptions(without, fakeEnv({})).isOk());
  TransportFlagValues udp_client;
  udp_client.transport = "discovery-client-udp";
  udp_client.discovery_server = "127.0.0.1:12000";
  auto client = resolveTransportOptions(udp_client, fakeEnv({}));
  ASSERT_TRUE(client.isOk()) << client.status().toString();
  EXPECT_EQ(client->mode, TransportMode::kDiscoveryClientUdp);
}

TEST(TransportOptions, RosDomainIdIsHonouredAfterOurs) {
  auto ros = resolveTransportOptions(TransportFlagValues{}, fakeEnv({{"ROS_DOMAIN_ID", "42"}}));
  ASSERT_TRUE(ros.isOk()) << ros.status().toString();
  EXPECT_EQ(ros->domain_id, 42u);
  auto ours = resolveTransportOptions(TransportFlagValues{},
                                      fakeEnv({{"ROS_DOMAIN_ID", "42"}, {"ASYMOV_DOMAIN_ID", "7"}}));
  ASSERT_TRUE(ours.isOk());
  EXPECT_EQ(ours->domain_id, 7u);
  TransportFlagValues flag;
  flag.domain_id = "3";
  EXPECT_EQ(resolveTransportOptions(flag, fakeEnv({{"ROS_DOMAIN_ID", "42"}}))->domain_id, 3u);
  auto bad = resolveTransportOptions(TransportFlagValues{}, fakeEnv({{"ROS_DOMAIN_ID", "500"}}));
  ASSERT_FALSE(bad.isOk());
  EXPECT_NE(bad.status().message().find("ROS_DOMAIN_ID"), std::string::npos) << bad.status().message();
}

TEST(TransportOptions, SecurityNeedsACompleteEnclave) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("asymov_enclave_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  TransportFlagValues flags;
  flags.security = dir.string();
  auto missing = resolveTransportOptions(flags, fakeEnv({}));
  ASSERT_FALSE(missing.isOk());
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
  EXPECT_NE(missing.status().message().find("no such enclave directory"), std::string::npos);
  fs::create_directories(dir);
  for (const char* name : kEnclaveFiles) {
    auto partial =
        resolveTransportOptions(TransportFlagValues{}, fakeEnv({{"ASYMOV_SECURITY", dir.string()}}));
    ASSERT_FALSE(partial.isOk()) << name;
    EXPECT_NE(partial.status().message().find((dir / name).string() + ": missing from the enclave"),
              std::string::npos)
        << partial.status().message();
    std::ofstream(dir / name) << "x";
  }
  auto complete = resolveTransportOptions(flags, fakeEnv({}));
  ASSERT_TRUE(complete.isOk()) << complete.status().toString();
  EXPECT_EQ(complete->security_enclave, dir.string());
  EXPECT_EQ(joinFailureExitCode(permissionDenied("x")), kExitInputError);
  EXPECT_EQ(joinFailureExitCode(unavailable("x")), kExitUnavailable);
  fs::remove_all(dir);
}

TEST(TransportOptions, CliFlagsAreParsed) {
  CLI::App app("test");
  TransportFlagValues values;
  addTransportFlags(app, values);
  const char* argv[] = {"prog", "--domain", "9", "--transport", "udp-only", "--profiles", "/x"};
  app.parse(7, const_cast<char**>(argv));
  auto options = resolveTransportOptions(values, fakeEnv({{"ASYMOV_DOMAIN_ID", "3"}}));
  ASSERT_TRUE(options.isOk());
  EXPECT_EQ(options->domain_id, 9u);
  EXPECT_EQ(options->mode, TransportMode::kUdpOnly);
  EXPECT_EQ(profilesDirectory(*options), "/x");
}

TEST(TransportOptions, MissingProfilesDirectoryIsAClearError) {
  TransportOptions options;
  options.profiles_dir = "/nonexistent/profiles";
  options.domain_id = 1;
  auto participant = ParticipantFactory::create(options, "test");
  ASSERT_FALSE(participant.isOk());
  EXPECT_EQ(participant.status().code(), StatusCode::kNotFound);
  EXPECT_NE(participant.status().message().find("/nonexistent/profiles/endpoints.xml:1:1"), std::string::npos)
      << participant.status().message();
}

TEST(RpcTypes, DeadlineRoundTripsThroughWireNanoseconds) {
  EXPECT_EQ(deadlineToWireNs(Deadline::never()), 0);
  EXPECT_EQ(deadlineFromWireNs(0).at(), Clock::time_point::max());
  auto deadline = Deadline::in(std::chrono::seconds(5));
  auto back = deadlineFromWireNs(deadlineToWireNs(deadline));
  auto error = std::chrono::abs(back.at() - deadline.at());
  EXPECT_LT(error, std::chrono::milliseconds(50));
  EXPECT_TRUE(deadlineFromWireNs(deadlineToWireNs(Deadline::in(std::chrono::seconds(-1)))).expired());
}

TEST(RpcTypes, StatusRoundTripsThroughWire) {
  Status status(StatusCode::kUnavailable, "gone", "worker-3");
  Status back = statusFromWire(statusToWire(status));
  EXPECT_EQ(back.code(), StatusCode::kUnavailable);
  EXPECT_EQ(back.message(), "gone");
  EXPECT_EQ(back.source(), "worker-3");
}

}  // namespace
}  // namespace asymov::transport
