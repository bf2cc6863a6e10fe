// ROS 2 interop across DDS vendors: a Cyclone DDS "ROS 2 node" (cyclone_ros2_node) and the asymov
// ROS 2 gateway (ros2_gateway_harness, Fast DDS) as real processes on a private domain over UDP.
// The node checks paths, markers and results itself (exit 0 = all passed); this test checks the
// exit codes and that the gateway received the request's files byte for byte (the domain, grown
// past 100 kB, crosses the wire in fragments).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "child_process.h"
#include "private_domain.h"

namespace {

namespace fs = std::filesystem;
using asymov::transport::testing::ChildProcess;
using namespace std::chrono_literals;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Ros2Interop, CycloneNodeSeesPathsAndMarkersAndGetsItsPlanByCorrelationId) {
  const auto domain = asymov::ros2::testing::privateDomainId();
  const fs::path work = fs::temp_directory_path() / ("asymov-ros2-interop-" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path problem = fs::path(ASYMOV_SOURCE_DIR) / "problems" / "b5";

  ChildProcess gateway(ROS2_GATEWAY_HARNESS,
                       {"--out", (work / "received").string(), "--requests", "2", "--timeout", "120",
                        "--domain", std::to_string(domain), "--transport", "udp-only"},
                       (work / "gateway.log").string());
  ASSERT_GT(gateway.pid(), 0);
  ASSERT_TRUE(gateway.waitForLog("ready", 30s)) << gateway.log();

  // Cyclone's default configuration (its default interface, multicast discovery), as a ROS 2 node
  // with rmw_cyclonedds uses it. Restricted to 127.0.0.1 it never discovers Fast DDS here: Fast DDS
  // announces the host's other addresses.
  ::unsetenv("CYCLONEDDS_URI");
  ChildProcess node(CYCLONE_ROS2_NODE, {std::to_string(domain), problem.string(), "f1", "90"},
                    (work / "node.log").string());
  ASSERT_GT(node.pid(), 0);
  ASSERT_TRUE(node.waitExit(120s)) << "cyclone_ros2_node did not finish\n" << node.log() << gateway.log();
  EXPECT_EQ(node.exitCode(), 0) << "cyclone_ros2_node:\n" << node.log() << "\ngateway:\n" << gateway.log();
  std::cout << node.log();
  ASSERT_TRUE(gateway.waitExit(30s)) << gateway.log();
  EXPECT_EQ(gateway.exitCode(), 0) << gateway.log();

  // The requests arrived intact: the broken one first, then the real problem, byte for byte.
  const fs::path broken = work / "received" / "1";
  const fs::path real = work / "received" / "2";
  EXPECT_NE(readText(broken / "correlation_id").find("-broken"), std::string::npos);
  EXPECT_TRUE(fs::exists(broken / "broken.pddl"));
  EXPECT_NE(readText(real / "correlation_id").find("-plan"), std::string::npos);
  EXPECT_EQ(readText(real / "scene.yaml"), readText(problem / "scene.yaml"));
  // The node grows the domain by 100 lines of 1000-character comments (cyclone_ros2_node.c).
  std::string padded = readText(problem / "domain.pddl");
  for (int i = 0; i < 100; ++i) padded += ";" + std::string(999, 'x') + "\n";
  EXPECT_EQ(readText(real / "domain.pddl"), padded);
  EXPECT_EQ(readText(real / "problem.pddl"), readText(problem / "problem.pddl"));
  EXPECT_FALSE(readText(real / "problem.pddl").empty());
  if (!::testing::Test::HasFailure()) fs::remove_all(work);
}

// A fresh ROS 2 node whose very first request has a large answer (B1's result, hundreds of kB, in
// fragments): 20 nodes one after the other, each a new Cyclone DDS process, against one gateway.
TEST(Ros2Interop, AFreshNodesFirstLargeResultArrives20Times) {
  constexpr int kRuns = 20;
  const auto domain = asymov::ros2::testing::privateDomainId();
  const fs::path work = fs::temp_directory_path() / ("asymov-ros2-first-large-" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work);
  const fs::path problem = fs::path(ASYMOV_SOURCE_DIR) / "problems" / "b1";
  ChildProcess gateway(ROS2_GATEWAY_HARNESS,
                       {"--out", (work / "received").string(), "--requests", std::to_string(kRuns),
                        "--timeout", "600", "--domain", std::to_string(domain), "--transport", "udp-only"},
                       (work / "gateway.log").string());
  ASSERT_GT(gateway.pid(), 0);
  ASSERT_TRUE(gateway.waitForLog("ready", 30s)) << gateway.log();
  ::unsetenv("CYCLONEDDS_URI");
  int arrived = 0;
  for (int run = 0; run < kRuns; ++run) {
    ChildProcess node(CYCLONE_ROS2_NODE,
                      {std::to_string(domain), problem.string(), "f1", "60", "first-large"},
                      (work / ("node-" + std::to_string(run) + ".log")).string());
    ASSERT_GT(node.pid(), 0);
    ASSERT_TRUE(node.waitExit(90s)) << "cyclone_ros2_node did not finish\n" << node.log();
    if (node.exitCode() == 0) {
      ++arrived;
    } else {
      ADD_FAILURE() << "run " << run << ": cyclone_ros2_node exit " << node.exitCode().value_or(-1) << "\n"
                    << node.log();
    }
  }
  EXPECT_EQ(arrived, kRuns);
  std::cout << arrived << " of " << kRuns << " fresh nodes got their first (large) result\n";
  ASSERT_TRUE(gateway.waitExit(60s)) << gateway.log();
  EXPECT_EQ(gateway.exitCode(), 0) << gateway.log();
  if (!::testing::Test::HasFailure()) fs::remove_all(work);
}

#ifdef ASYMOV_COORDINATOR
// The same ROS 2 node against asymov-coordinator --ros2 (embedded roadmaps, UDP only).
TEST(Ros2Interop, CycloneNodeGetsItsPlanFromTheCoordinator) {
  const auto domain = asymov::ros2::testing::privateDomainId();
  const fs::path work = fs::temp_directory_path() / ("asymov-ros2-coordinator-" + std::to_string(::getpid()));
  fs::remove_all(work);
  fs::create_directories(work / "requests");
  ChildProcess coordinator(ASYMOV_COORDINATOR,
                           {"--embedded-roadmaps", "--ros2", "--domain", std::to_string(domain),
                            "--transport", "udp-only", "--work-dir", (work / "requests").string()},
                           (work / "coordinator.log").string());
  ASSERT_GT(coordinator.pid(), 0);
  ::unsetenv("CYCLONEDDS_URI");
  ChildProcess node(
      CYCLONE_ROS2_NODE,
      {std::to_string(domain), (fs::path(ASYMOV_SOURCE_DIR) / "problems" / "b5").string(), "f1", "90"},
      (work / "node.log").string());
  ASSERT_TRUE(node.waitExit(120s)) << "cyclone_ros2_node did not finish\n" << node.log() << coordinator.log();
  EXPECT_EQ(node.exitCode(), 0) << "cyclone_ros2_node:\n"
                                << node.log() << "\ncoordinator:\n"
                                << coordinator.log();
  std::cout << node.log();
  coordinator.signal(SIGTERM);
  EXPECT_TRUE(coordinator.waitExit(30s)) << coordinator.log();
  if (!::testing::Test::HasFailure()) fs::remove_all(work);
}
#endif

}  // namespace
