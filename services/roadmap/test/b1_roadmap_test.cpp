// Roadmap tests on the real B1 scene (problems/b1/scene.yaml): F1 stays out from under the beam,
// F2 reaches FB under it, BB in front of the door blocks F1's way to the alcove, F2 cannot enter it.
#include <gtest/gtest.h>

#include "asymov/geometry/scene_loader.h"
#include "asymov/roadmap/path_processing.h"
#include "asymov/roadmap/roadmap.h"
#include "test_scenes.h"

namespace asymov::roadmap {
namespace {

using geometry::PlacedBody;
using testing::pathValid;

class B1RoadmapTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    Diagnostics diagnostics;
    auto scene = geometry::loadScene(std::string(ASYMOV_PROBLEMS_DIR) + "/b1/scene.yaml", diagnostics);
    ASSERT_TRUE(scene.isOk()) << diagnostics.toString();
    scene_ = new geometry::Scene(*scene);
    auto world = geometry::CollisionWorld::create(*scene_);
    ASSERT_TRUE(world.isOk()) << world.status().toString();
    world_ = new std::shared_ptr<const geometry::CollisionWorld>(*world);
  }
  static void TearDownTestSuite() {
    delete scene_;
    delete world_;
  }
  static RoadmapSettings settings(std::uint64_t seed = 1) {
    RoadmapSettings s;
    s.seed = seed;
    return s;
  }
  // F1's roadmap saturates at ~200 nodes; F2's keeps growing slowly, 300 nodes are enough here.
  std::unique_ptr<Roadmap> grown(const std::string& robot, int nodes = 600) {
    auto rm =
        std::make_unique<Roadmap>(*world_, (*world_)->robotBody(robot), RoadmapType::kTransit, settings());
    rm->extend(nodes, Deadline::in(std::chrono::seconds(60)));
    return rm;
  }
  static geometry::Scene* scene_;
  static std::shared_ptr<const geometry::CollisionWorld>* world_;
};
geometry::Scene* B1RoadmapTest::scene_ = nullptr;
std::shared_ptr<const geometry::CollisionWorld>* B1RoadmapTest::world_ = nullptr;

TEST_F(B1RoadmapTest, F1HasNoNodeUnderTheBeam) {
  const auto rm = grown("f1");
  ASSERT_GT(rm->numNodes(), 20u);
  for (NodeId n = 0; n < static_cast<NodeId>(rm->numNodes()); ++n) {
    const Pose2& p = rm->node(n);
    EXPECT_FALSE(p.x > 0.1 && p.x < 6.0 && p.y > 7.0 && p.y < 9.9)
        << "node " << n << " at " << p.x << ", " << p.y;
  }
}

TEST_F(B1RoadmapTest, F2ReachesTheFlatBoxUnderTheBeam) {
  const auto& world = **world_;
  auto rm = grown("f2", 300);
  const auto* grasp = scene_->grasp("f2", "fb");
  ASSERT_NE(grasp, nullptr);
  const Pose2 fb = scene_->object("fb")->initial;
  const Pose2 grasp_pose = fb.compose(grasp->object_in_robot.inverse());  // robot pose holding fb
  const auto start = rm->addNode(scene_->robot("f2")->initial);
  const auto goal = rm->addNode(grasp_pose);
  ASSERT_TRUE(start && goal);
  const PlacedBody others[] = {{world.objectBody("fb"), fb},
                               {world.objectBody("bb"), scene_->object("bb")->initial}};
  const BodyId allowed[] = {world.objectBody("fb")};
  const NodeId targets[] = {*goal};
  EXPECT_FALSE(rm->nodeFreeOf(*goal, others));  // forks under the pallet...
  const auto path = rm->shortestPathToAny(*start, targets, others, Deadline::in(std::chrono::seconds(10)),
                                          nullptr, allowed);
  ASSERT_TRUE(path);  // ...allowed for the object being grasped
  EXPECT_TRUE(pathValid(*rm, *path, std::span(others).subspan(1)));
}

TEST_F(B1RoadmapTest, BigBoxInFrontOfTheDoorBlocksF1AndMovingItClearsTheWay) {
  const auto& world = **world_;
  auto rm = grown("f1");
  const auto start = rm->addNode(scene_->robot("f1")->initial);
  const auto goal = rm->addNode({17.8, 1.55, 0.0});  // inside the alcove
  ASSERT_TRUE(start && goal);
  ASSERT_TRUE(rm->sameComponent(*start, *goal));
  const NodeId targets[] = {*goal};
  ASSERT_TRUE(rm->shortestPathToAny(*start, targets, {}, Deadline::in(std::chrono::seconds(20))));
  const BodyId bb = world.objectBody("bb");
  const PlacedBody blocked[] = {{bb, scene_->object("bb")->initial}};
  QueryStats stats;
  EXPECT_FALSE(
      rm->shortestPathToAny(*start, targets, blocked, Deadline::in(std::chrono::seconds(20)), &stats));
  EXPECT_FALSE(stats.deadline_hit);
  const PlacedBody moved[] = {{bb, {8.0, 8.5, 0.0}}};  // out of the way, in a corner of room A
  const auto path = rm->shortestPathToAny(*start, targets, moved, Deadline::in(std::chrono::seconds(20)));
  ASSERT_TRUE(path);
  EXPECT_TRUE(pathValid(*rm, *path, moved));
  const Path shorter = shortcut(*rm, *path, moved, 100, 1);
  EXPECT_TRUE(pathValid(*rm, shorter, moved));
  EXPECT_LE(shorter.length, path->length);
}

TEST_F(B1RoadmapTest, F2CannotEnterTheAlcove) {
  auto rm = grown("f2", 300);
  const auto start = rm->addNode(scene_->robot("f2")->initial);
  ASSERT_TRUE(start);
  // Any F2 node inside the alcove is in another component than F2's start.
  for (NodeId n = 0; n < static_cast<NodeId>(rm->numNodes()); ++n) {
    const Pose2& p = rm->node(n);
    if (p.x > 16.1 && p.y < 2.9) {
      EXPECT_FALSE(rm->sameComponent(*start, n)) << "node " << n;
    }
  }
}

}  // namespace
}  // namespace asymov::roadmap
