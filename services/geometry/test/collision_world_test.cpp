// CollisionWorld (FCL backend) against hand-computed cases: box/box, cylinder, sphere, rotated boxes,
// composed bodies, grasp overlap, conditional obstacles, distances, hashes and thread safety.
#include "asymov/geometry/collision_world.h"

#include <gtest/gtest.h>

#include <limits>
#include <thread>

#include "test_scenes.h"

namespace asymov::geometry {
namespace {

using testing::box;
using testing::crate;
using testing::cylinder;
using testing::forklift;
using testing::sphere;

std::shared_ptr<const CollisionWorld> make(const Scene& scene) {
  auto world = CollisionWorld::create(scene);
  EXPECT_TRUE(world.isOk()) << world.status().toString();
  return world.isOk() ? *world : nullptr;
}

// One static unit box obstacle centred at (5, 5); a robot that is a unit box; objects of 1 m.
Scene unitBoxes() {
  Scene s;
  s.bounds = {0, 10, 0, 10};
  s.obstacles.push_back({"block", {box(1, 1, 1, 5, 5)}, ""});
  RobotModel r;
  r.name = "cube";
  r.shapes = {box(1, 1, 1)};
  s.robots.push_back(r);
  RobotModel c;
  c.name = "round";
  c.shapes = {cylinder(0.5, 1.0)};
  s.robots.push_back(c);
  s.objects.push_back(crate("a", {}, 1.0));
  s.objects.push_back(crate("b", {}, 1.0));
  return s;
}

TEST(CollisionWorld, BoxBoxTouchingCollidesSeparatedByOneCentimetreDoesNot) {
  auto world = make(unitBoxes());
  const BodyId cube = world->robotBody("cube");
  ASSERT_NE(cube, kNoBody);
  EXPECT_FALSE(world->isStaticValid(cube, {4.0, 5.0, 0}));  // faces touch at x = 4.5
  EXPECT_TRUE(world->isStaticValid(cube, {3.99, 5.0, 0}));  // 1 cm gap
  EXPECT_FALSE(world->isStaticValid(cube, {4.2, 5.3, 0}));  // overlapping
  EXPECT_TRUE(world->isStaticValid(cube, {5.0, 6.01, 0}));  // above, 1 cm gap
  EXPECT_EQ(world->staticCollisions(cube, {4.0, 5.0, 0}), std::vector<std::string>{"block"});
  const BodyId a = world->objectBody("a"), b = world->objectBody("b");
  EXPECT_TRUE(world->collide(a, {1, 1, 0}, b, {2.0, 1, 0}));
  EXPECT_FALSE(world->collide(a, {1, 1, 0}, b, {2.01, 1, 0}));
  // Distances are those of the shapes grown by the contact padding (1 mm each).
  EXPECT_NEAR(world->bodyDistance(a, {1, 1, 0}, b, {2.01, 1, 0}), 0.01 - 2 * CollisionWorld::kContactPadding,
              1e-6);
}

TEST(CollisionWorld, GapsNarrowerThanTheContactPaddingCountAsContact) {
  // Regression: an exact touch (f1's body edge at x = 2.45 where f2's began, B3 seed 2) was free for
  // the planner's check and a collision for the independent validator; now no pose closer than the
  // padding is accepted, so rounding cannot decide.
  auto world = make(unitBoxes());
  const BodyId a = world->objectBody("a"), b = world->objectBody("b"), cube = world->robotBody("cube");
  EXPECT_TRUE(world->collide(a, {1, 1, 0}, b, {2.0 + 1e-12, 1, 0}));
  EXPECT_TRUE(world->collide(a, {1, 1, 0}, b, {2.0015, 1, 0}));  // 1.5 mm < 2 x 1 mm
  EXPECT_FALSE(world->collide(a, {1, 1, 0}, b, {2.0025, 1, 0}));
  EXPECT_FALSE(world->isStaticValid(cube, {3.9995, 5.0, 0}));  // 0.5 mm from the block
  EXPECT_TRUE(world->isStaticValid(cube, {3.998, 5.0, 0}));
}

TEST(CollisionWorld, RotatedBoxUsesItsDiagonal) {
  auto world = make(unitBoxes());
  const BodyId cube = world->robotBody("cube");
  // Rotated by 45 degrees, the cube reaches sqrt(0.5) = 0.7071 along x.
  EXPECT_TRUE(world->isStaticValid(cube, {5.0 - 0.5 - 0.7071 - 0.01, 5.0, M_PI / 4}));
  EXPECT_FALSE(world->isStaticValid(cube, {5.0 - 0.5 - 0.7071 + 0.01, 5.0, M_PI / 4}));
  EXPECT_TRUE(world->isStaticValid(cube, {5.0 - 0.5 - 0.5 - 0.01, 5.0, M_PI / 2}));
}

TEST(CollisionWorld, CylinderAgainstBox) {
  auto world = make(unitBoxes());
  const BodyId round = world->robotBody("round");
  EXPECT_TRUE(world->isStaticValid(round, {3.99, 5.0, 0}));
  EXPECT_FALSE(world->isStaticValid(round, {4.02, 5.0, 0}));
  // Near the box corner (4.5, 4.5): the cylinder reaches it only when closer than its radius.
  const double d = 0.5 / std::sqrt(2.0);
  EXPECT_TRUE(world->isStaticValid(round, {4.5 - d - 0.01, 4.5 - d - 0.01, 0}));
  EXPECT_FALSE(world->isStaticValid(round, {4.5 - d + 0.02, 4.5 - d + 0.02, 0}));
  // A cube at the same corner distance collides (its corner reaches farther).
  EXPECT_FALSE(world->isStaticValid(world->robotBody("cube"), {4.5 - d - 0.01, 4.5 - d - 0.01, 0}));
  EXPECT_NEAR(world->staticClearance(round, {3.0, 5.0, 0}), 1.0, 1e-3);
}

TEST(CollisionWorld, SphereAndHeights) {
  Scene s = unitBoxes();
  s.obstacles.push_back({"ball", {sphere(0.5, 8, 8, 2.0)}, ""});  // floating at z 1.5..2.5
  auto world = make(s);
  const BodyId cube = world->robotBody("cube");  // z 0..1
  EXPECT_TRUE(world->isStaticValid(cube, {8, 8, 0}));
  Scene tall = s;
  tall.robots[0].shapes = {box(1, 1, 1.6)};
  auto tall_world = make(tall);
  EXPECT_FALSE(tall_world->isStaticValid(tall_world->robotBody("cube"), {8, 8, 0}));
}

TEST(CollisionWorld, BoundsCoverTheWholeFootprint) {
  auto world = make(unitBoxes());
  const BodyId cube = world->robotBody("cube");
  EXPECT_TRUE(world->isStaticValid(cube, {0.5, 0.5, 0}));
  EXPECT_FALSE(world->isStaticValid(cube, {0.49, 2, 0}));
  EXPECT_FALSE(world->isStaticValid(cube, {0.6, 2, M_PI / 4}));  // rotated corner sticks out
  EXPECT_FALSE(world->insideBounds(cube, {9.6, 2, 0}));
}

// A corridor: two walls along y = 0.5 and y = 2.5, so y in (0.6, 2.4) is free.
Scene corridor() {
  Scene s;
  s.bounds = {0, 10, 0, 3};
  s.obstacles.push_back({"south", {box(10, 0.2, 1, 5, 0.5)}, ""});
  s.obstacles.push_back({"north", {box(10, 0.2, 1, 5, 2.5)}, ""});
  s.robots.push_back(forklift("r"));
  s.objects.push_back(crate("c", {}, 0.6));
  s.objects.push_back(crate("wide", {}, 1.6));
  s.objects.push_back(crate("c2", {}, 0.6));
  GraspModel g;
  g.robot = "r";
  g.object = "c";
  g.object_in_robot = {0.85, 0, 0};  // crate x 0.55..1.15 in the robot frame, 5 cm from the body
  g.both_ends = true;
  g.overlap_parts = {"forks"};
  s.grasps.push_back(g);
  GraspModel w = g;
  w.object = "wide";
  w.object_in_robot = {1.35, 0, 0};
  w.both_ends = false;
  s.grasps.push_back(w);
  return s;
}

TEST(CollisionWorld, CarriedObjectCollidesWithAWallWhileTheRobotAloneDoesNot) {
  auto world = make(corridor());
  const BodyId robot = world->robotBody("r");
  const BodyId carrying = world->composedBody("r", "wide");
  ASSERT_NE(carrying, kNoBody);
  EXPECT_EQ(world->bodyName(carrying), "r-wide");
  EXPECT_EQ(world->bodyShapes(carrying).size(), 3u);
  // Robot width 0.6 fits the corridor (free y 0.6..2.4); carrying the 1.6 m box at y = 1.2 its
  // box reaches y 0.4 (the south wall's top face is y = 0.6).
  EXPECT_TRUE(world->isStaticValid(robot, {3, 1.2, 0}));
  EXPECT_FALSE(world->isStaticValid(carrying, {3, 1.2, 0}));
  EXPECT_EQ(world->staticCollisions(carrying, {3, 1.2, 0}), std::vector<std::string>{"south"});
  EXPECT_TRUE(world->isStaticValid(carrying, {3, 1.5, 0}));
  // Turned slightly, the robot still fits but the box does not.
  EXPECT_TRUE(world->isStaticValid(robot, {3, 1.5, 0.2}));
  EXPECT_FALSE(world->isStaticValid(carrying, {3, 1.5, 0.2}));
}

TEST(CollisionWorld, ComposedBodiesBothEnds) {
  auto world = make(corridor());
  const BodyId forward = world->composedBody("r", "c"), back = world->composedBody("r", "c", true);
  ASSERT_NE(forward, kNoBody);
  ASSERT_NE(back, kNoBody);
  EXPECT_NE(forward, back);
  EXPECT_EQ(world->composedBody("r", "wide", true), kNoBody);  // not both_ends
  EXPECT_EQ(world->composedBody("r", "nothing"), kNoBody);
  EXPECT_EQ(world->composedRobot(forward), world->robotBody("r"));
  EXPECT_EQ(world->composedObject(forward), world->objectBody("c"));
  EXPECT_NEAR(std::fabs(world->composedGrasp(back).yaw), M_PI, 1e-12);
  EXPECT_EQ(world->bodyKind(forward), BodyKind::kComposed);
  // The carried crate (x 2.55..3.15, y 1.2..1.8) reaches a crate beside it that neither the body
  // (x up to 2.5) nor the forks (y up to 1.7) reach.
  const BodyId robot = world->robotBody("r"), c2 = world->objectBody("c2");
  EXPECT_TRUE(world->collide(forward, {2, 1.5, 0}, c2, {2.85, 2.08, 0}));
  EXPECT_FALSE(world->collide(robot, {2, 1.5, 0}, c2, {2.85, 2.08, 0}));
  EXPECT_FALSE(world->collide(forward, {2, 1.5, 0}, c2, {2.85, 2.11, 0}));
  // Held from the other end the crate is at the same place, rotated by pi: same answers.
  EXPECT_TRUE(world->collide(back, {2, 1.5, 0}, c2, {2.85, 2.08, 0}));
}

TEST(CollisionWorld, ForksMayOverlapTheirObjectOnlyWithTheFlag) {
  auto world = make(corridor());
  const BodyId robot = world->robotBody("r"), c = world->objectBody("c");
  const Pose2 robot_pose{3, 1.5, 0};
  const Pose2 at_grasp = robot_pose.compose({0.85, 0, 0});  // forks under the crate
  EXPECT_TRUE(world->collide(robot, robot_pose, c, at_grasp));
  EXPECT_FALSE(world->collide(robot, robot_pose, c, at_grasp, /*allow_grasp_overlap=*/true));
  EXPECT_FALSE(world->collide(c, at_grasp, robot, robot_pose, true));  // symmetric
  // The body may never overlap it, flag or not.
  EXPECT_TRUE(world->collide(robot, robot_pose, c, robot_pose.compose({0.6, 0, 0}), true));
  // Another object without a grasp for these forks cannot sit on them... "wide" has a grasp too,
  // so use a robot without grasps: a second fork-lift's forks may not overlap "c".
  Scene s = corridor();
  s.robots.push_back(forklift("other"));
  auto world2 = make(s);
  EXPECT_TRUE(
      world2->collide(world2->robotBody("other"), robot_pose, world2->objectBody("c"), at_grasp, true));
  // isValid combines both.
  const PlacedBody others[] = {{c, at_grasp}};
  EXPECT_FALSE(world->isValid(robot, robot_pose, others));
  EXPECT_TRUE(world->isValid(robot, robot_pose, others, true));
}

TEST(CollisionWorld, ConditionalObstacleIsABodyNotStatic) {
  Scene s = corridor();
  s.obstacles.push_back({"gate", {box(0.1, 1.8, 1, 6, 1.5)}, "(gate-open g)"});
  auto world = make(s);
  const BodyId gate = world->obstacleBody("gate");
  ASSERT_NE(gate, kNoBody);
  EXPECT_EQ(world->obstacleBody("south"), kNoBody);  // unconditional: static, not a body
  EXPECT_EQ(world->obstacleCondition(gate), "(gate-open g)");
  const BodyId robot = world->robotBody("r");
  EXPECT_TRUE(world->isStaticValid(robot, {5.6, 1.5, 0}));
  EXPECT_TRUE(world->collide(robot, {5.6, 1.5, 0}, gate, {}));
  EXPECT_FALSE(world->collide(robot, {3.0, 1.5, 0}, gate, {}));
  const PlacedBody closed[] = {{gate, {}}};
  EXPECT_FALSE(world->isValid(robot, {5.6, 1.5, 0}, closed));
}

TEST(CollisionWorld, StaticClearance) {
  auto world = make(corridor());
  const BodyId robot = world->robotBody("r");
  // Robot body half width 0.3 at y = 1.5: 0.6 to the south wall's face at y = 0.6.
  EXPECT_NEAR(world->staticClearance(robot, {3, 1.5, 0}), 0.6 - CollisionWorld::kContactPadding, 1e-4);
  EXPECT_DOUBLE_EQ(world->staticClearance(robot, {3, 0.8, 0}), 0.0);
}

TEST(CollisionWorld, HashesFollowTheGeometry) {
  const Scene base = corridor();
  auto w1 = make(base);
  auto w2 = make(base);
  EXPECT_EQ(w1->geometryHash(), w2->geometryHash());
  Scene moved = base;
  moved.obstacles[0].shapes[0].offset.y += 0.01;
  EXPECT_NE(make(moved)->geometryHash(), w1->geometryHash());
  Scene other_robot = base;
  other_robot.robots[0].shapes[0].size_x = 1.1;
  auto w3 = make(other_robot);
  EXPECT_EQ(w3->geometryHash(), w1->geometryHash());  // robots are not the environment
  EXPECT_NE(w3->bodyHash(w3->robotBody("r")), w1->bodyHash(w1->robotBody("r")));
  EXPECT_EQ(w3->bodyHash(w3->objectBody("c")), w1->bodyHash(w1->objectBody("c")));
}

TEST(CollisionWorld, CountsChecksAndRejectsUnknownIds) {
  auto world = make(corridor());
  const auto before = world->checksPerformed();
  EXPECT_FALSE(world->isStaticValid(world->robotBody("r"), {3, 0.8, 0}));
  EXPECT_GT(world->checksPerformed(), before);
  EXPECT_EQ(world->bodyName(99), "");
  EXPECT_TRUE(world->bodyShapes(-1).empty());
  EXPECT_FALSE(world->isStaticValid(99, {3, 1.5, 0}));
  EXPECT_FALSE(world->collide(99, {}, 0, {}));
}

TEST(CollisionWorld, NonFinitePosesAreNeverValid) {
  auto world = make(corridor());
  const BodyId robot = world->robotBody("r"), c = world->objectBody("c");
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(world->isStaticValid(robot, {nan, 1.5, 0}));
  EXPECT_FALSE(world->isStaticValid(robot, {3, 1.5, inf}));
  EXPECT_TRUE(world->collide(robot, {3, 1.5, 0}, c, {nan, 0, 0}));
  EXPECT_DOUBLE_EQ(world->staticClearance(robot, {3, nan, 0}), 0.0);
  EXPECT_TRUE(world->staticCollisions(robot, {nan, nan, nan}).empty());
}

TEST(CollisionWorld, CreateRejectsGraspsOfUnknownBodies) {
  Scene s = corridor();
  s.grasps[0].object = "ghost";
  auto world = CollisionWorld::create(s);
  ASSERT_FALSE(world.isOk());
  EXPECT_NE(world.status().message().find("ghost"), std::string::npos);
}

TEST(CollisionWorld, ConcurrentQueriesAgreeWithSequentialOnes) {
  auto world = make(corridor());
  const BodyId robot = world->robotBody("r"), carrying = world->composedBody("r", "wide");
  std::vector<Pose2> poses;
  for (int i = 0; i < 400; ++i)
    poses.push_back({1 + 0.02 * i, 1.5 + 0.3 * std::sin(0.1 * i), 0.3 * std::sin(0.37 * i)});
  auto classify = [&](const Pose2& p) {
    return static_cast<char>(2 * world->isStaticValid(robot, p) + world->isStaticValid(carrying, p));
  };
  std::vector<char> expected;
  for (const auto& p : poses) expected.push_back(classify(p));
  std::vector<char> got[2];
  std::thread threads[2];
  for (int t = 0; t < 2; ++t) {
    threads[t] = std::thread([&, t] {
      for (int repeat = 0; repeat < 5; ++repeat) {
        got[t].clear();
        for (const auto& p : poses) got[t].push_back(classify(p));
      }
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(got[0], expected);
  EXPECT_EQ(got[1], expected);
  EXPECT_GT(std::count(expected.begin(), expected.end(), 3), 10);  // both valid
  EXPECT_GT(std::count(expected.begin(), expected.end(), 2), 10);  // robot only
  EXPECT_GT(std::count(expected.begin(), expected.end(), 0), 10);  // neither
}

}  // namespace
}  // namespace asymov::geometry
