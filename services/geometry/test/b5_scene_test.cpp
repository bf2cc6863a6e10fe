// The B5 scene (locked door): the door panel is a conditional obstacle that blocks the way from
// room A to room B until it is removed; the key station and door area regions are where B5 says.
#include <gtest/gtest.h>

#include <array>

#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/scene_loader.h"
#include "grid_reachability.h"

namespace asymov::geometry {
namespace {

TEST(B5Scene, LockedDoor) {
  Diagnostics d;
  auto scene = loadScene(std::string(ASYMOV_PROBLEMS_DIR) + "/b5/scene.yaml", d);
  ASSERT_TRUE(scene.isOk()) << d.toString();
  auto world_or = CollisionWorld::create(*scene);
  ASSERT_TRUE(world_or.isOk());
  const CollisionWorld& world = **world_or;
  const BodyId f1 = world.robotBody("f1"), door = world.obstacleBody("d1");
  ASSERT_NE(f1, kNoBody);
  ASSERT_NE(door, kNoBody);
  EXPECT_EQ(world.obstacleCondition(door), "(door-open d1)");
  ASSERT_NE(world.composedBody("f1", "box1"), kNoBody);

  const Region* key = scene->region("key_station");
  const Region* area = scene->region("door_area");
  ASSERT_NE(key, nullptr);
  ASSERT_NE(area, nullptr);
  EXPECT_EQ(*key, (Region{"key_station", 1.5, 2.5, 7.5, 8.5}));
  EXPECT_TRUE(area->contains(9.0, 5.0));
  EXPECT_LT(area->xmax, 10.0);  // in room A, in front of the door
  ASSERT_NE(scene->region("goal"), nullptr);
  EXPECT_GT(scene->region("goal")->xmin, 10.1);  // in room B
  // Named configurations at the key station and in the door area are valid for F1, door closed.
  const std::array<PlacedBody, 1> closed{{{door, {}}}};
  for (const char* name : {"key-station", "door-front"}) {
    const Pose2* p = scene->namedConfiguration(name);
    ASSERT_NE(p, nullptr) << name;
    EXPECT_TRUE(world.isValid(f1, *p, closed)) << name;
  }
  EXPECT_TRUE(key->contains(scene->namedConfiguration("key-station")->x,
                            scene->namedConfiguration("key-station")->y));
  EXPECT_TRUE(
      area->contains(scene->namedConfiguration("door-front")->x, scene->namedConfiguration("door-front")->y));

  const testing::GridWindow door_zone{6.0, 14.0, 0.2, 9.8, 0.1, 8};
  const std::array<PlacedBody, 0> open{};
  auto in_room_b = [](const Pose2& p) { return p.x > 11.5; };
  EXPECT_TRUE(testing::reachable(world, f1, {8.2, 5, 0}, door_zone, open, in_room_b));
  EXPECT_FALSE(testing::reachable(world, f1, {8.2, 5, 0}, door_zone, closed, in_room_b));
  const BodyId carrying = world.composedBody("f1", "box1");
  EXPECT_TRUE(testing::reachable(world, carrying, {7.5, 5, 0}, door_zone, open, in_room_b));
  EXPECT_FALSE(testing::reachable(world, carrying, {7.5, 5, 0}, door_zone, closed, in_room_b));
}

}  // namespace
}  // namespace asymov::geometry
