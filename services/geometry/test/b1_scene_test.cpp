// The B1 scene (two rooms, relay) checked with the collision world: the beam stops F1 but not F2,
// the alcove admits F1 (also carrying FB) but not F2, BB blocks the door, nothing starts in collision.
#include <gtest/gtest.h>

#include <array>

#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/scene_loader.h"
#include "grid_reachability.h"

namespace asymov::geometry {
namespace {

using testing::GridWindow;
using testing::reachable;

class B1Scene : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    Diagnostics d;
    auto scene = loadScene(std::string(ASYMOV_PROBLEMS_DIR) + "/b1/" + GetParam(), d);
    ASSERT_TRUE(scene.isOk()) << d.toString();  // includes: nothing starts in collision
    EXPECT_TRUE(d.empty());
    scene_ = *scene;
    auto world = CollisionWorld::create(scene_);
    ASSERT_TRUE(world.isOk()) << world.status().toString();
    world_ = *world;
    f1_ = world_->robotBody("f1");
    f2_ = world_->robotBody("f2");
    fb_ = world_->objectBody("fb");
    bb_ = world_->objectBody("bb");
    ASSERT_NE(f1_, kNoBody);
    ASSERT_NE(f2_, kNoBody);
    ASSERT_NE(fb_, kNoBody);
    ASSERT_NE(bb_, kNoBody);
  }

  // Is the footprint of object `fb` carried by composed body at `pose` inside the goal region?
  bool fbInGoal(BodyId composed, const Pose2& pose) const {
    const Region* goal = scene_.region("goal");
    const Pose2 object = pose.compose(world_->composedGrasp(composed));
    for (double sx : {-0.5, 0.5}) {
      for (double sy : {-0.4, 0.4}) {
        const Pose2 corner = object.compose({sx, sy, 0});
        if (!goal->contains(corner.x, corner.y)) return false;
      }
    }
    return true;
  }

  Scene scene_;
  std::shared_ptr<const CollisionWorld> world_;
  BodyId f1_ = kNoBody, f2_ = kNoBody, fb_ = kNoBody, bb_ = kNoBody;
};

TEST_P(B1Scene, SteeringModel) {
  const bool carlike = std::string(GetParam()).find("carlike") != std::string::npos;
  for (const auto& r : scene_.robots) {
    EXPECT_EQ(r.steering, carlike ? Steering::kReedsShepp : Steering::kHolonomic);
    if (carlike) {
      EXPECT_DOUBLE_EQ(r.turning_radius, 1.0);
    }
  }
}

TEST_P(B1Scene, NothingStartsInCollision) {
  std::vector<PlacedBody> placed;
  for (const auto& r : scene_.robots) placed.push_back({world_->robotBody(r.name), r.initial});
  for (const auto& o : scene_.objects) placed.push_back({world_->objectBody(o.name), o.initial});
  for (const auto& p : placed)
    EXPECT_TRUE(world_->isValid(p.body, p.pose, placed)) << world_->bodyName(p.body);
}

TEST_P(B1Scene, BeamStopsF1ButNotF2) {
  const Pose2 under_beam{3.0, 8.5, 0};
  EXPECT_FALSE(world_->isStaticValid(f1_, under_beam));
  EXPECT_EQ(world_->staticCollisions(f1_, under_beam), std::vector<std::string>{"beam"});
  EXPECT_TRUE(world_->isStaticValid(f2_, under_beam));
  EXPECT_FALSE(world_->isStaticValid(f1_, {3.0, 7.5, M_PI / 2}));
  EXPECT_TRUE(world_->isStaticValid(f2_, {3.0, 7.5, M_PI / 2}));
  // F2 can take FB from under the beam (from either end); F1 cannot reach its grasp poses.
  const Pose2 fb = scene_.object("fb")->initial;
  for (bool reversed : {false, true}) {
    const BodyId f2fb = world_->composedBody("f2", "fb", reversed);
    const BodyId f1fb = world_->composedBody("f1", "fb", reversed);
    const Pose2 f2_at = fb.compose(world_->composedGrasp(f2fb).inverse());
    const Pose2 f1_at = fb.compose(world_->composedGrasp(f1fb).inverse());
    EXPECT_TRUE(world_->isStaticValid(f2fb, f2_at)) << reversed;
    EXPECT_FALSE(world_->collide(f2_, f2_at, fb_, fb, true));
    EXPECT_FALSE(world_->isStaticValid(f1_, f1_at)) << reversed;
  }
}

TEST_P(B1Scene, AlcoveAdmitsF1AndF1CarryingFbButNotF2) {
  const Pose2 in_opening{16.0, 1.55, 0};
  EXPECT_FALSE(world_->isStaticValid(f2_, in_opening));
  EXPECT_EQ(world_->staticCollisions(f2_, in_opening), std::vector<std::string>{"alcove-west"});
  EXPECT_TRUE(world_->isStaticValid(f1_, in_opening));
  const BodyId f1fb = world_->composedBody("f1", "fb");
  EXPECT_TRUE(world_->isStaticValid(f1fb, in_opening));
  EXPECT_TRUE(world_->isStaticValid(f1fb, {17.3, 1.55, 0}));
  EXPECT_TRUE(fbInGoal(f1fb, {17.3, 1.55, 0}));

  const GridWindow room_b{10.2, 19.9, 0.2, 9.8, 0.1, 8};
  const std::array<PlacedBody, 0> none{};
  auto fb_goal = [&](BodyId composed) {
    return [&, composed](const Pose2& p) { return fbInGoal(composed, p); };
  };
  EXPECT_TRUE(reachable(*world_, f1fb, {13, 5, 0}, room_b, none, fb_goal(f1fb)));
  EXPECT_TRUE(reachable(*world_, world_->composedBody("f1", "fb", true), {13, 5, 0}, room_b, none,
                        fb_goal(world_->composedBody("f1", "fb", true))));
  const BodyId f2fb = world_->composedBody("f2", "fb");
  EXPECT_FALSE(reachable(*world_, f2fb, {13, 5, 0}, room_b, none, fb_goal(f2fb)));
  // F2 alone cannot get its body into the alcove either (it would fit inside, but not through).
  EXPECT_TRUE(world_->isStaticValid(f2_, {18.0, 1.5, M_PI}));
  EXPECT_FALSE(reachable(*world_, f2_, {13, 5, 0}, room_b, none,
                         [](const Pose2& p) { return p.x > 16.2 && p.y < 2.9; }));
}

TEST_P(B1Scene, BigBoxBlocksTheDoorForBothRobots) {
  const GridWindow door_zone{6.0, 14.0, 0.2, 9.8, 0.1, 8};
  const std::array<PlacedBody, 1> bb{{{bb_, scene_.object("bb")->initial}}};
  const std::array<PlacedBody, 0> none{};
  auto in_room_b = [](const Pose2& p) { return p.x > 11.5; };
  for (BodyId robot : {f1_, f2_}) {
    EXPECT_TRUE(reachable(*world_, robot, {7, 2, 0}, door_zone, none, in_room_b)) << world_->bodyName(robot);
    EXPECT_FALSE(reachable(*world_, robot, {7, 2, 0}, door_zone, bb, in_room_b)) << world_->bodyName(robot);
  }
}

TEST_P(B1Scene, GraspsAsTheBenchmarkSays) {
  EXPECT_EQ(world_->composedBody("f1", "bb"), kNoBody);  // F1 cannot take BB
  EXPECT_EQ(scene_.grasps.size(), 3u);
  for (auto [r, o] : {std::pair{"f2", "bb"}, {"f2", "fb"}, {"f1", "fb"}}) {
    EXPECT_NE(world_->composedBody(r, o), kNoBody) << r << o;
    EXPECT_NE(world_->composedBody(r, o, true), kNoBody) << r << o;
  }
  EXPECT_EQ(world_->bodyName(world_->composedBody("f1", "fb")), "f1-fb");
  EXPECT_DOUBLE_EQ(scene_.grasp("f2", "fb")->object_in_robot.x, 1.45);
  EXPECT_DOUBLE_EQ(scene_.grasp("f1", "fb")->object_in_robot.x, 1.15);
  const Region* goal = scene_.region("goal");
  ASSERT_NE(goal, nullptr);
  EXPECT_EQ(*goal, (Region{"goal", 17.5, 19.5, 0.5, 2.5}));
}

INSTANTIATE_TEST_SUITE_P(Files, B1Scene, ::testing::Values("scene.yaml", "scene-carlike.yaml"),
                         [](const auto& info) {
                           return std::string(info.param).find("carlike") != std::string::npos
                                      ? std::string("CarLike")
                                      : std::string("Holonomic");
                         });

}  // namespace
}  // namespace asymov::geometry
