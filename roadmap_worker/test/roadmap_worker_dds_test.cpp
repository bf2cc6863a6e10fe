// Multi-process tests of asymov-roadmap-worker: the real worker binary is started as a child process
// (its own domain id and a pid-unique worker id) and driven with an RpcClient. Extending F2's
// roadmap in B1 and querying a path must give exactly what the library gives in process with the
// same seed and calls; validate_path rejects a path through a wall; bad input is a clear status; a
// SIGKILLed worker is UNAVAILABLE long before the call's deadline.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/idl/roadmapPubSubTypes.h"
#include "asymov/roadmap/roadmap.h"
#include "asymov/roadmap_rpc/roadmap_codec.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/rpc_client.h"
#include "asymov/transport/shm_cleanup.h"
#include "child_process.h"
#include "roadmap_worker_app.h"

namespace asymov::roadmap_worker {
namespace {

using namespace std::chrono_literals;
namespace wire = asymov::roadmap_rpc;
using geometry::Pose2;
using transport::testing::ChildProcess;

constexpr auto kDiscovery = 20s;
constexpr auto kLong = 60s;
constexpr std::uint64_t kSeed = 3;
constexpr std::uint32_t kNodes = 120;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string sceneFile() { return std::string(ASYMOV_PROBLEMS_DIR) + "/b1/scene.yaml"; }

class RoadmapWorkerDdsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    tag_ = std::string(info->name()) + "-" + std::to_string(::getpid());
    // 91..99: apart from the participant tests (1..90), transport tests (100..199), task worker (200..).
    options_.domain_id = 91 + static_cast<std::uint32_t>(::getpid() % 9);
    log_dir_ = std::filesystem::temp_directory_path() / ("asymov_roadmap_worker_" + tag_);
    std::filesystem::create_directories(log_dir_);
    worker_id_ = "roadmap-test-" + std::to_string(::getpid());
  }
  void TearDown() override {
    client_.reset();
    participant_.reset();
    if (!HasFailure()) std::filesystem::remove_all(log_dir_);
  }

  void startWorker() {
    worker_ = std::make_unique<ChildProcess>(
        ROADMAP_WORKER_BIN,
        std::vector<std::string>{"--id", worker_id_, "--threads", "2", "--domain",
                                 std::to_string(options_.domain_id)},
        (log_dir_ / "worker.log").string());
    ASSERT_GT(worker_->pid(), 0);
    ASSERT_TRUE(worker_->waitForLog("READY " + worker_id_, kDiscovery)) << worker_->log();
    auto participant = transport::ParticipantFactory::create(options_, "test-" + tag_);
    ASSERT_TRUE(participant.isOk()) << participant.status().toString();
    participant_ = *participant;
    transport::RpcClientOptions client_options;
    client_options.server_id = worker_id_;
    auto client = transport::RpcClient::create(participant_, client_options);
    ASSERT_TRUE(client.isOk()) << client.status().toString();
    client_ = std::move(*client);
    Status ready = client_->waitForServer(Deadline::in(kDiscovery));
    ASSERT_TRUE(ready.isOk()) << ready.toString();
  }

  // One call: the decoded reply or the status.
  template <typename Reply, typename Request>
  StatusOr<Reply> call(const std::string& method, Request request) {
    request.protocol_version(transport::protocolVersion());
    auto reply = client_->call(method, encodeMessage(request), Deadline::in(kLong)).get();
    if (!reply.status.isOk()) return reply.status;
    return decodeMessage<Reply>(reply.payload, method + " reply");
  }

  StatusOr<wire::LoadSceneReply> loadScene(const std::string& yaml, const std::string& name) {
    wire::LoadSceneRequest request;
    request.file_name(name);
    request.yaml_text(yaml);
    return call<wire::LoadSceneReply>("load_scene", request);
  }

  StatusOr<wire::ExtendReply> extend(const std::string& robot, std::uint32_t n, std::uint64_t seed) {
    wire::ExtendRequest request;
    request.robot(robot);
    request.n_nodes(n);
    request.seed(seed);
    return call<wire::ExtendReply>("extend", request);
  }

  std::string tag_;
  transport::TransportOptions options_;
  std::filesystem::path log_dir_;
  std::string worker_id_;
  std::unique_ptr<ChildProcess> worker_;
  std::shared_ptr<transport::Participant> participant_;
  std::unique_ptr<transport::RpcClient> client_;
};

TEST_F(RoadmapWorkerDdsTest, ExtendAndPathMatchTheLibrary) {
  ASSERT_NO_FATAL_FAILURE(startWorker());
  auto loaded = loadScene(readFile(sceneFile()), sceneFile());
  ASSERT_TRUE(loaded.isOk()) << loaded.status().toString();
  EXPECT_EQ(loaded->num_robots(), 2u);

  // The same calls in process.
  Diagnostics diagnostics;
  auto scene = geometry::loadScene(sceneFile(), diagnostics);
  ASSERT_TRUE(scene.isOk()) << diagnostics.toString();
  auto world = geometry::CollisionWorld::create(*scene);
  ASSERT_TRUE(world.isOk()) << world.status().toString();
  roadmap::Roadmap local(*world, (*world)->robotBody("f2"), roadmap::RoadmapType::kTransit,
                         settingsFor(*scene->robot("f2"), kSeed));
  const int local_added = local.extend(static_cast<int>(kNodes), Deadline::in(kLong));

  auto extended = extend("f2", kNodes, kSeed);
  ASSERT_TRUE(extended.isOk()) << extended.status().toString();
  EXPECT_GT(extended->num_nodes(), 20u);
  EXPECT_EQ(extended->nodes_added(), static_cast<std::uint32_t>(local_added));
  EXPECT_EQ(extended->num_nodes(), local.numNodes());
  EXPECT_EQ(extended->num_edges(), local.numEdges());

  // F2 from its initial pose in room A to room B, through the door.
  const Pose2 start{5, 5, M_PI / 2}, target{14, 7, 0};
  wire::PathRequest path_request;
  path_request.robot("f2");
  path_request.start(wire::poseToWire(start));
  path_request.targets().push_back(wire::poseToWire(target));
  auto remote = call<wire::PathReply>("path", path_request);
  ASSERT_TRUE(remote.isOk()) << remote.status().toString();

  auto local_start = local.addNode(start);
  auto local_target = local.addNode(target);
  ASSERT_TRUE(local_start && local_target);
  const std::vector<roadmap::NodeId> targets{*local_target};
  auto local_path = local.shortestPathToAny(*local_start, targets, {}, Deadline::in(kLong));
  ASSERT_TRUE(local_path.has_value());
  ASSERT_TRUE(remote->found());
  EXPECT_DOUBLE_EQ(remote->length(), local_path->length);
  ASSERT_EQ(remote->waypoints().size(), local_path->waypoints.size());
  EXPECT_DOUBLE_EQ(remote->waypoints().back().x(), local_path->waypoints.back().x);
  EXPECT_DOUBLE_EQ(remote->waypoints().back().y(), local_path->waypoints.back().y);
  EXPECT_EQ(remote->num_nodes(), local.numNodes());
  EXPECT_EQ(remote->num_edges(), local.numEdges());
  std::printf("f2 TI seed %llu: %u nodes, %u edges after extend; path length %.4f m, %zu waypoints\n",
              static_cast<unsigned long long>(kSeed), extended->num_nodes(), extended->num_edges(),
              remote->length(), remote->waypoints().size());

  // The path found is valid for validate_path; blocked by F1 standing in the door, it is not.
  wire::ValidatePathRequest validate;
  validate.body("f2");
  validate.waypoints(remote->waypoints());
  auto valid = call<wire::ValidatePathReply>("validate_path", validate);
  ASSERT_TRUE(valid.isOk()) << valid.status().toString();
  EXPECT_TRUE(valid->valid());
  EXPECT_EQ(valid->first_invalid(), -1);
  wire::PlacedBody f1_in_door;
  f1_in_door.name("f1");
  f1_in_door.pose(wire::poseToWire({10, 5, 0}));
  validate.others().push_back(f1_in_door);
  auto blocked = call<wire::ValidatePathReply>("validate_path", validate);
  ASSERT_TRUE(blocked.isOk()) << blocked.status().toString();
  EXPECT_FALSE(blocked->valid());
  EXPECT_GT(blocked->first_invalid(), 0);

  // With F1 in the door there is no way into room B.
  path_request.others().push_back(f1_in_door);
  auto no_way = call<wire::PathReply>("path", path_request);
  ASSERT_TRUE(no_way.isOk()) << no_way.status().toString();
  EXPECT_FALSE(no_way->found());

  auto status = call<wire::StatusReply>("status", wire::StatusRequest{});
  ASSERT_TRUE(status.isOk()) << status.status().toString();
  ASSERT_EQ(status->roadmaps().size(), 1u);
  EXPECT_EQ(status->roadmaps()[0].body(), "f2");
  EXPECT_EQ(status->roadmaps()[0].type(), "TI");
  EXPECT_EQ(status->roadmaps()[0].num_nodes(), local.numNodes());
  EXPECT_EQ(status->roadmaps()[0].num_edges(), local.numEdges());
  EXPECT_GT(status->roadmaps()[0].memory_bytes(), 0u);
}

TEST_F(RoadmapWorkerDdsTest, ValidatePathRejectsAPathThroughAWall) {
  ASSERT_NO_FATAL_FAILURE(startWorker());
  ASSERT_TRUE(loadScene(readFile(sceneFile()), sceneFile()).isOk());
  // Room A to room B straight through wall-middle (x = 10) at y = 2, away from the door (y 4..6):
  // both end poses are free, the segment between them is not.
  wire::ValidatePathRequest request;
  request.body("f2");
  request.waypoints({wire::poseToWire({7, 2, 0}), wire::poseToWire({7.5, 2, 0}), wire::poseToWire({12, 2, 0}),
                     wire::poseToWire({13, 2, 0})});
  auto reply = call<wire::ValidatePathReply>("validate_path", request);
  ASSERT_TRUE(reply.isOk()) << reply.status().toString();
  EXPECT_FALSE(reply->valid());
  EXPECT_EQ(reply->first_invalid(), 2);
  // The same ends through the door are fine.
  request.waypoints({wire::poseToWire({7, 5, 0}), wire::poseToWire({13, 5, 0})});
  reply = call<wire::ValidatePathReply>("validate_path", request);
  ASSERT_TRUE(reply.isOk()) << reply.status().toString();
  EXPECT_TRUE(reply->valid());
  // Unknown body: NOT_FOUND naming it.
  request.body("f9");
  reply = call<wire::ValidatePathReply>("validate_path", request);
  EXPECT_EQ(reply.status().code(), StatusCode::kNotFound);
  EXPECT_NE(reply.status().message().find("'f9'"), std::string::npos) << reply.status().toString();
}

TEST_F(RoadmapWorkerDdsTest, BadInputGivesClearStatus) {
  ASSERT_NO_FATAL_FAILURE(startWorker());
  // Before any scene.
  auto early = extend("f2", 10, 1);
  EXPECT_EQ(early.status().code(), StatusCode::kFailedPrecondition) << early.status().toString();
  // A scene with a negative box size: INVALID_ARGUMENT with file:line.
  auto bad = loadScene(
      "format: 1\nbounds: {x: [0, 5], y: [0, 5]}\nobstacles:\n  - name: b\n"
      "    shapes:\n      - {box: [-1, 1, 1], at: [1, 1]}\n",
      "bad.yaml");
  EXPECT_EQ(bad.status().code(), StatusCode::kInvalidArgument) << bad.status().toString();
  EXPECT_NE(bad.status().message().find("bad.yaml:"), std::string::npos) << bad.status().toString();
  ASSERT_TRUE(loadScene(readFile(sceneFile()), sceneFile()).isOk());
  auto unknown = extend("f7", 10, 1);
  EXPECT_EQ(unknown.status().code(), StatusCode::kNotFound) << unknown.status().toString();
  // Path before the roadmap exists.
  wire::PathRequest path;
  path.robot("f1");
  path.start(wire::poseToWire({2, 2, 0}));
  path.targets().push_back(wire::poseToWire({3, 3, 0}));
  auto no_roadmap = call<wire::PathReply>("path", path);
  EXPECT_EQ(no_roadmap.status().code(), StatusCode::kFailedPrecondition) << no_roadmap.status().toString();
  // Garbage payload.
  auto garbage = client_->call("extend", transport::Bytes{1, 2, 3}, Deadline::in(kLong)).get();
  EXPECT_EQ(garbage.status.code(), StatusCode::kInvalidArgument) << garbage.status.toString();
}

TEST_F(RoadmapWorkerDdsTest, SigkilledWorkerGivesUnavailableBeforeDeadline) {
  ASSERT_NO_FATAL_FAILURE(startWorker());
  ASSERT_TRUE(loadScene(readFile(sceneFile()), sceneFile()).isOk());
  ASSERT_TRUE(extend("f1", 20, 1).isOk());
  worker_->signal(SIGKILL);
  ASSERT_TRUE(worker_->waitExit(10s));
  // A DEADLINE_EXCEEDED here would mean the loss went unnoticed until the 60 s deadline.
  auto after = extend("f1", 20, 1);
  EXPECT_EQ(after.status().code(), StatusCode::kUnavailable) << after.status().toString();
  EXPECT_FALSE(client_->serverAvailable());
  transport::cleanStaleSharedMemory();
}

}  // namespace
}  // namespace asymov::roadmap_worker
