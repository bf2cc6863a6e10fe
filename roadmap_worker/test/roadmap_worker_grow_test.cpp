// The worker's "grow" handler without DDS: a roadmap state is served once, then reused from memory,
// from the --roadmap-dir files after a restart, or rebuilt from a base snapshot the caller sends;
// unknown states, diverged bases and bad bodies give clear statuses. The grown roadmap equals local
// growth with the same operations.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "asymov/core/diagnostics.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/idl/roadmapPubSubTypes.h"
#include "asymov/roadmap_rpc/roadmap_codec.h"
#include "roadmap_worker_app.h"

namespace asymov::roadmap_worker {
namespace {

namespace wire = asymov::roadmap_rpc;
namespace fs = std::filesystem;

std::string sceneFile() { return std::string(ASYMOV_PROBLEMS_DIR) + "/b1/scene.yaml"; }

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class GrowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("asymov_grow_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    settings_.seed = 77;
    settings_.max_consecutive_failures = 2000;
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::unique_ptr<RoadmapWorkerApp> app() {
    RoadmapWorkerOptions options;
    options.roadmap_dir = dir_.string();
    auto worker = std::make_unique<RoadmapWorkerApp>(options);
    wire::LoadSceneRequest load;
    load.protocol_version(transport::protocolVersion());
    load.file_name(sceneFile());
    load.yaml_text(readFile(sceneFile()));
    auto loaded = worker->handleLoadScene({}, encodeMessage(load));
    EXPECT_TRUE(loaded.isOk()) << loaded.status().toString();
    return worker;
  }
  wire::GrowRequest request(std::uint64_t base, std::uint32_t base_nodes, std::uint32_t n) const {
    wire::GrowRequest r;
    r.protocol_version(transport::protocolVersion());
    r.body("f1");
    r.transfer(false);
    r.settings(wire::settingsToWire(settings_));
    r.base_hash(base);
    r.base_nodes(base_nodes);
    r.n_nodes(n);
    return r;
  }
  static StatusOr<wire::GrowReply> grow(RoadmapWorkerApp& worker, const wire::GrowRequest& r) {
    transport::RequestContext context;
    context.deadline = Deadline::in(std::chrono::seconds(60));
    auto reply = worker.handleGrow(context, encodeMessage(r));
    if (!reply.isOk()) return reply.status();
    return decodeMessage<wire::GrowReply>(*reply, "grow reply");
  }

  fs::path dir_;
  roadmap::RoadmapSettings settings_;
};

TEST_F(GrowTest, StatesAreReusedFromMemoryFilesAndSnapshots) {
  auto worker = app();
  auto first = grow(*worker, request(0, 0, 40));
  ASSERT_TRUE(first.isOk()) << first.status().toString();
  EXPECT_EQ(first->source(), "grown");
  EXPECT_EQ(first->nodes_added(), first->num_nodes());
  EXPECT_GT(first->num_nodes(), 10u);

  // The same request again (a restarted coordinator): served from memory, same bytes.
  auto again = grow(*worker, request(0, 0, 40));
  ASSERT_TRUE(again.isOk());
  EXPECT_EQ(again->source(), "memory");
  EXPECT_EQ(again->history_hash(), first->history_hash());
  EXPECT_EQ(again->snapshot(), first->snapshot());

  // Extend with one node the coordinator inserted; equals local growth with the same operations.
  auto ext = request(first->history_hash(), first->num_nodes(), 30);
  ext.inserted().push_back(wire::poseToWire({4.0, 3.0, 0.2}));
  auto second = grow(*worker, ext);
  ASSERT_TRUE(second.isOk()) << second.status().toString();
  EXPECT_EQ(second->source(), "grown");
  Diagnostics diagnostics;
  auto scene = geometry::loadScene(sceneFile(), diagnostics);
  ASSERT_TRUE(scene.isOk());
  auto world = geometry::CollisionWorld::create(*scene);
  ASSERT_TRUE(world.isOk());
  roadmap::Roadmap local(*world, (*world)->robotBody("f1"), roadmap::RoadmapType::kTransit, settings_);
  local.extend(40, Deadline::never());
  local.addNode({4.0, 3.0, 0.2});
  local.extend(30, Deadline::never());
  auto bytes = wire::snapshotBytes(local);
  ASSERT_TRUE(bytes.isOk());
  EXPECT_EQ(transport::Bytes(second->snapshot().begin(), second->snapshot().end()), *bytes);

  // A restarted worker with the same --roadmap-dir: the state comes from its file.
  auto restarted = app();
  auto from_file = grow(*restarted, ext);
  ASSERT_TRUE(from_file.isOk()) << from_file.status().toString();
  EXPECT_EQ(from_file->source(), "file");
  EXPECT_EQ(from_file->snapshot(), second->snapshot());
}

TEST_F(GrowTest, UnknownBaseNeedsASnapshot) {
  auto worker = app();
  auto first = grow(*worker, request(0, 0, 30));
  ASSERT_TRUE(first.isOk());
  auto ext = request(first->history_hash(), first->num_nodes(), 20);
  // Another worker, without --roadmap-dir and never asked before: the state is unknown to it.
  RoadmapWorkerOptions options;
  auto fresh = std::make_unique<RoadmapWorkerApp>(options);
  wire::LoadSceneRequest load;
  load.protocol_version(transport::protocolVersion());
  load.file_name(sceneFile());
  load.yaml_text(readFile(sceneFile()));
  ASSERT_TRUE(fresh->handleLoadScene({}, encodeMessage(load)).isOk());
  auto unknown = grow(*fresh, ext);
  EXPECT_EQ(unknown.status().code(), StatusCode::kNotFound) << unknown.status().toString();
  EXPECT_NE(unknown.status().message().find("send base_snapshot"), std::string::npos);
  ext.base_snapshot(first->snapshot());
  auto rebuilt = grow(*fresh, ext);
  ASSERT_TRUE(rebuilt.isOk()) << rebuilt.status().toString();
  EXPECT_EQ(rebuilt->source(), "snapshot");
  auto direct = grow(*worker, request(first->history_hash(), first->num_nodes(), 20));
  ASSERT_TRUE(direct.isOk());
  EXPECT_EQ(direct->snapshot(), rebuilt->snapshot());
}

TEST_F(GrowTest, BadRequestsGiveClearStatuses) {
  auto worker = app();
  auto bad_body = request(0, 0, 10);
  bad_body.body("nobody");
  auto r1 = grow(*worker, bad_body);
  EXPECT_EQ(r1.status().code(), StatusCode::kNotFound);
  EXPECT_NE(r1.status().message().find("nobody"), std::string::npos);
  auto bad_settings = request(0, 0, 10);
  auto s = settings_;
  s.connection_radius = -1;
  bad_settings.settings(wire::settingsToWire(s));
  EXPECT_EQ(grow(*worker, bad_settings).status().code(), StatusCode::kInvalidArgument);
  // A Reeds-Shepp radius far below the scene's size aborted the worker in OMPL's precision asserts
  // (the wire fuzzer's crash: 8e-96 m); poses far outside the bounds never reach the steering.
  auto tiny_radius = request(0, 0, 50);
  s = settings_;
  s.steering = geometry::Steering::kReedsShepp;
  s.turning_radius = 8.04e-96;
  tiny_radius.settings(wire::settingsToWire(s));
  auto r0 = grow(*worker, tiny_radius);
  EXPECT_EQ(r0.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r0.status().message().find("turning_radius"), std::string::npos) << r0.status().toString();
  // Edges longer than twice the bounds' diagonal (B1: 2 x 22.4 m) are refused: each one costs
  // length / resolution checks (the fuzzer's 6e175 m radius took 37 s).
  auto long_edges = request(0, 0, 5);
  s = settings_;
  s.connection_radius = 6e175;
  long_edges.settings(wire::settingsToWire(s));
  auto r3 = grow(*worker, long_edges);
  EXPECT_EQ(r3.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r3.status().message().find("connection_radius"), std::string::npos) << r3.status().toString();
  s = settings_;
  s.steering = geometry::Steering::kReedsShepp;
  auto far_away = request(0, 0, 5);
  s.turning_radius = 1.0;
  far_away.settings(wire::settingsToWire(s));
  far_away.inserted({wire::poseToWire({1e300, -1e300, 0})});
  EXPECT_TRUE(grow(*worker, far_away).isOk());
  auto first = grow(*worker, request(0, 0, 20));
  ASSERT_TRUE(first.isOk());
  auto diverged = request(first->history_hash(), first->num_nodes() + 3, 10);
  auto r2 = grow(*worker, diverged);
  EXPECT_EQ(r2.status().code(), StatusCode::kFailedPrecondition) << r2.status().toString();
  RoadmapWorkerApp no_scene;
  EXPECT_EQ(grow(no_scene, request(0, 0, 10)).status().code(), StatusCode::kFailedPrecondition);
}

// validate_path honours the request's deadline (a path across a large scene is ~1e8 checks).
TEST_F(GrowTest, ValidatePathStopsAtItsDeadline) {
  auto worker = app();
  wire::ValidatePathRequest r;
  r.protocol_version(transport::protocolVersion());
  r.body("f1");
  r.waypoints({wire::poseToWire({2, 2, 0}), wire::poseToWire({8, 2, 0})});  // 300 checks at 2 cm
  transport::RequestContext context;
  context.deadline = Deadline::in(std::chrono::seconds(60));
  auto reply = worker->handleValidatePath(context, encodeMessage(r));
  ASSERT_TRUE(reply.isOk()) << reply.status().toString();
  auto decoded = decodeMessage<wire::ValidatePathReply>(*reply, "validate_path reply");
  ASSERT_TRUE(decoded.isOk());
  EXPECT_TRUE(decoded->valid());
  context.deadline = Deadline::in(std::chrono::seconds(0));
  auto late = worker->handleValidatePath(context, encodeMessage(r));
  EXPECT_EQ(late.status().code(), StatusCode::kDeadlineExceeded) << late.status().toString();
}

// grasp_set / placement_set (issue 4's queries) on the roadmaps grown by "extend" (B1: f2 takes fb
// from under the beam, which f1 is too tall for).
TEST_F(GrowTest, GraspAndPlacementSets) {
  auto worker = app();
  transport::RequestContext context;
  context.deadline = Deadline::in(std::chrono::seconds(60));
  auto extend = [&](const std::string& object) {
    wire::ExtendRequest r;
    r.protocol_version(transport::protocolVersion());
    r.robot("f2");
    r.object(object);
    r.n_nodes(80);
    r.seed(5);
    return worker->handleExtend(context, encodeMessage(r));
  };
  Diagnostics diagnostics;
  auto scene = geometry::loadScene(sceneFile(), diagnostics);
  ASSERT_TRUE(scene.isOk());
  const auto* fb = scene->object("fb");
  const auto* grasp = scene->grasp("f2", "fb");
  ASSERT_TRUE(fb != nullptr && grasp != nullptr);

  wire::GraspSetRequest g;
  g.protocol_version(transport::protocolVersion());
  g.robot("f2");
  g.object("fb");
  g.object_pose(wire::poseToWire(fb->initial));
  auto no_roadmap = worker->handleGraspSet(context, encodeMessage(g));
  EXPECT_EQ(no_roadmap.status().code(), StatusCode::kFailedPrecondition) << no_roadmap.status().toString();
  ASSERT_TRUE(extend("").isOk());
  auto bytes = worker->handleGraspSet(context, encodeMessage(g));
  ASSERT_TRUE(bytes.isOk()) << bytes.status().toString();
  auto grasps = decodeMessage<wire::GraspSetReply>(*bytes, "grasp_set reply");
  ASSERT_TRUE(grasps.isOk());
  ASSERT_GE(grasps->nodes().size(), 1u);
  for (std::size_t i = 0; i < grasps->nodes().size(); ++i) {
    geometry::Pose2 held = wire::poseFromWire(grasps->robot_poses()[i]).compose(grasp->object_in_robot);
    if (grasps->reversed()[i]) held.yaw = geometry::normalizeAngle(held.yaw + M_PI);
    EXPECT_NEAR(held.x, fb->initial.x, 1e-9);
    EXPECT_NEAR(held.y, fb->initial.y, 1e-9);
    EXPECT_NEAR(std::fabs(geometry::normalizeAngle(held.yaw - fb->initial.yaw)), 0.0, 1e-9);
  }
  g.object("nothing");
  EXPECT_EQ(worker->handleGraspSet(context, encodeMessage(g)).status().code(), StatusCode::kNotFound);

  ASSERT_TRUE(extend("fb").isOk());
  wire::PlacementSetRequest p;
  p.protocol_version(transport::protocolVersion());
  p.robot("f2");
  p.object("fb");
  p.max_nodes(0);
  auto placed = worker->handlePlacementSet(context, encodeMessage(p));
  ASSERT_TRUE(placed.isOk()) << placed.status().toString();
  auto set = decodeMessage<wire::PlacementSetReply>(*placed, "placement_set reply");
  ASSERT_TRUE(set.isOk());
  EXPECT_GT(set->nodes().size(), 0u);
  EXPECT_LE(set->nodes().size(), set->nodes_checked());
  auto world = geometry::CollisionWorld::create(*scene);
  ASSERT_TRUE(world.isOk());
  for (const auto& pose : set->object_poses()) {
    EXPECT_TRUE((*world)->isStaticValid((*world)->objectBody("fb"), wire::poseFromWire(pose)));
  }
  p.max_nodes(2);
  auto few =
      decodeMessage<wire::PlacementSetReply>(*worker->handlePlacementSet(context, encodeMessage(p)), "reply");
  ASSERT_TRUE(few.isOk());
  EXPECT_LE(few->nodes().size(), 2u);
}

}  // namespace
}  // namespace asymov::roadmap_worker
