// Tests of the roadmap service wire helpers: the property the distributed mode rests on — a roadmap
// grown on a worker (snapshot, replayed insertions, extension, snapshot back) equals the roadmap
// grown locally with the same operations — plus settings round trip, history hashes, bad snapshots.
#include "asymov/roadmap_rpc/roadmap_codec.h"

#include <gtest/gtest.h>

#include "asymov/core/diagnostics.h"
#include "asymov/geometry/scene_loader.h"

namespace asymov::roadmap_rpc {
namespace {

class RoadmapCodecTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Diagnostics diagnostics;
    auto scene = geometry::loadScene(std::string(ASYMOV_PROBLEMS_DIR) + "/b1/scene.yaml", diagnostics);
    ASSERT_TRUE(scene.isOk()) << diagnostics.toString();
    auto world = geometry::CollisionWorld::create(*scene);
    ASSERT_TRUE(world.isOk()) << world.status().toString();
    world_ = *world;
    body_ = world_->robotBody("f1");
    settings_.seed = 42;
    settings_.max_consecutive_failures = 2000;
  }
  std::unique_ptr<roadmap::Roadmap> fresh() const {
    return std::make_unique<roadmap::Roadmap>(world_, body_, roadmap::RoadmapType::kTransit, settings_);
  }
  static void expectEqual(const roadmap::Roadmap& a, const roadmap::Roadmap& b) {
    ASSERT_EQ(a.numNodes(), b.numNodes());
    ASSERT_EQ(a.numEdges(), b.numEdges());
    for (std::size_t i = 0; i < a.numNodes(); ++i) {
      const auto& p = a.node(static_cast<roadmap::NodeId>(i));
      const auto& q = b.node(static_cast<roadmap::NodeId>(i));
      ASSERT_EQ(p.x, q.x) << i;
      ASSERT_EQ(p.y, q.y) << i;
      ASSERT_EQ(p.yaw, q.yaw) << i;
    }
    for (std::size_t i = 0; i < a.numEdges(); ++i) {
      ASSERT_EQ(a.edges()[i].a, b.edges()[i].a) << i;
      ASSERT_EQ(a.edges()[i].b, b.edges()[i].b) << i;
    }
  }
  std::shared_ptr<const geometry::CollisionWorld> world_;
  geometry::BodyId body_ = geometry::kNoBody;
  roadmap::RoadmapSettings settings_;
};

TEST_F(RoadmapCodecTest, GrowingThroughSnapshotsEqualsLocalGrowth) {
  const geometry::Pose2 inserted{3.0, 2.5, 0.3};
  // Embedded: create, grow, the search inserts a node, learning grows again.
  auto local = fresh();
  local->extend(60, Deadline::never());
  local->addNode(inserted);
  local->extend(40, Deadline::never());

  // Distributed: the worker grows and sends a snapshot; the coordinator's copy gets the inserted node;
  // the worker replays it on its own copy, grows, and sends the result back.
  auto worker = fresh();
  worker->extend(60, Deadline::never());
  auto first = snapshotBytes(*worker);
  ASSERT_TRUE(first.isOk()) << first.status().toString();
  auto copy = roadmapFromSnapshot(*first, world_, body_, roadmap::RoadmapType::kTransit, settings_);
  ASSERT_TRUE(copy.isOk()) << copy.status().toString();
  (*copy)->addNode(inserted);
  // The worker restarted meanwhile: it reloads the base state from the snapshot (sampler continues).
  auto reloaded = roadmapFromSnapshot(*first, world_, body_, roadmap::RoadmapType::kTransit, settings_);
  ASSERT_TRUE(reloaded.isOk());
  (*reloaded)->addNode((*copy)->node(static_cast<roadmap::NodeId>(worker->numNodes())));
  (*reloaded)->extend(40, Deadline::never());
  auto second = snapshotBytes(**reloaded);
  ASSERT_TRUE(second.isOk());
  auto result = roadmapFromSnapshot(*second, world_, body_, roadmap::RoadmapType::kTransit, settings_);
  ASSERT_TRUE(result.isOk());
  expectEqual(*local, **result);
}

TEST_F(RoadmapCodecTest, SnapshotWithOtherSettingsIsRefused) {
  auto map = fresh();
  map->extend(20, Deadline::never());
  auto bytes = snapshotBytes(*map);
  ASSERT_TRUE(bytes.isOk());
  auto other = settings_;
  other.seed = 43;
  auto loaded = roadmapFromSnapshot(*bytes, world_, body_, roadmap::RoadmapType::kTransit, other);
  EXPECT_EQ(loaded.status().code(), StatusCode::kFailedPrecondition) << loaded.status().toString();
  (*bytes)[bytes->size() / 2] ^= 0x5a;
  auto corrupt = roadmapFromSnapshot(*bytes, world_, body_, roadmap::RoadmapType::kTransit, settings_);
  EXPECT_EQ(corrupt.status().code(), StatusCode::kDataLoss) << corrupt.status().toString();
}

TEST_F(RoadmapCodecTest, SettingsRoundTripAndChecks) {
  settings_.steering = geometry::Steering::kReedsShepp;
  settings_.turning_radius = 1.7;
  settings_.cycle_factor = 1.5;
  const auto back = settingsFromWire(settingsToWire(settings_));
  EXPECT_EQ(back.seed, settings_.seed);
  EXPECT_EQ(back.steering, geometry::Steering::kReedsShepp);
  EXPECT_EQ(back.turning_radius, 1.7);
  EXPECT_EQ(back.cycle_factor, 1.5);
  EXPECT_EQ(back.max_consecutive_failures, 2000);
  EXPECT_TRUE(checkSettings(back).isOk());
  auto bad = back;
  bad.connection_radius = 0;
  EXPECT_NE(checkSettings(bad).message().find("connection_radius"), std::string::npos);
  bad = back;
  bad.max_neighbours = 0;
  EXPECT_FALSE(checkSettings(bad).isOk());
}

TEST(HistoryHashTest, DependsOnEveryOperation) {
  const std::vector<geometry::Pose2> none;
  const std::vector<geometry::Pose2> one{{1, 2, 0.5}};
  const std::vector<geometry::Pose2> moved{{1, 2, 0.5000001}};
  const auto h = nextHistoryHash(7, none, 100);
  EXPECT_EQ(h, nextHistoryHash(7, none, 100));
  EXPECT_NE(h, nextHistoryHash(8, none, 100));
  EXPECT_NE(h, nextHistoryHash(7, none, 101));
  EXPECT_NE(h, nextHistoryHash(7, one, 100));
  EXPECT_NE(nextHistoryHash(7, one, 100), nextHistoryHash(7, moved, 100));
  EXPECT_NE(h, 0u);
}

}  // namespace
}  // namespace asymov::roadmap_rpc
