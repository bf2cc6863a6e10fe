// Tests of shortcutting (keeps validity, shortens, keeps the car-like constraint) and time
// parameterisation.
#include "asymov/roadmap/path_processing.h"

#include <gtest/gtest.h>

#include "test_scenes.h"

namespace asymov::roadmap {
namespace {

using geometry::PlacedBody;
using testing::makeWorld;
using testing::openRoom;
using testing::pathValid;
using testing::settingsFor;
using testing::twoRooms;

// Curvature and no-sideways-motion check of a car-like path.
::testing::AssertionResult carLike(const Path& path, double radius) {
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    const Pose2& a = path.waypoints[i - 1];
    const Pose2& b = path.waypoints[i];
    const double ds = geometry::distance(a, b);
    const double dyaw = geometry::angleDistance(a, b);
    if (dyaw > ds / radius * 1.02 + 1e-9)
      return ::testing::AssertionFailure() << "step " << i << " turns " << dyaw << " rad over " << ds << " m";
    const double lateral = -std::sin(a.yaw) * (b.x - a.x) + std::cos(a.yaw) * (b.y - a.y);
    if (std::fabs(lateral) > ds * (std::sin(dyaw) + 0.01) + 1e-9)
      return ::testing::AssertionFailure() << "step " << i << " moves sideways by " << lateral;
  }
  return ::testing::AssertionSuccess();
}

TEST(PathProcessingTest, ShortcutKeepsValidityAndShortens) {
  const auto scene = twoRooms();
  const auto world = makeWorld(scene);
  Roadmap roadmap(world, world->robotBody("r"), RoadmapType::kTransit, settingsFor(scene, "r"));
  roadmap.extend(300, Deadline::in(std::chrono::seconds(20)));
  const auto start = roadmap.addNode({1.0, 1.0, 0.0});
  const auto goal = roadmap.addNode({11.0, 4.5, 1.5});
  ASSERT_TRUE(start && goal);
  const NodeId targets[] = {*goal};
  const PlacedBody others[] = {{world->objectBody("o"), {3.0, 3.0, 0.0}}};
  const auto path = roadmap.shortestPathToAny(*start, targets, others, Deadline::never());
  ASSERT_TRUE(path);
  const Path shorter = shortcut(roadmap, *path, others, 200, 3);
  EXPECT_TRUE(pathValid(roadmap, shorter, others));
  EXPECT_LT(shorter.length, path->length - 1e-3);
  EXPECT_EQ(shorter.waypoints.front(), path->waypoints.front());
  EXPECT_EQ(shorter.waypoints.back(), path->waypoints.back());
  EXPECT_EQ(shorter.nodes.front(), *start);
  EXPECT_EQ(shorter.nodes.back(), *goal);
  // Same seed, same result.
  const Path again = shortcut(roadmap, *path, others, 200, 3);
  EXPECT_EQ(again.waypoints, shorter.waypoints);
}

TEST(PathProcessingTest, CarLikePathsRespectTheTurningRadiusBeforeAndAfterShortcut) {
  const auto scene = openRoom(geometry::Steering::kReedsShepp);
  const auto world = makeWorld(scene);
  const auto settings = settingsFor(scene, "r");
  ASSERT_EQ(settings.steering, geometry::Steering::kReedsShepp);
  Roadmap roadmap(world, world->robotBody("r"), RoadmapType::kTransit, settings);
  roadmap.extend(200, Deadline::in(std::chrono::seconds(30)));
  const auto start = roadmap.addNode({1.5, 1.5, 0.0});
  const auto goal = roadmap.addNode({8.5, 5.0, M_PI});
  ASSERT_TRUE(start && goal);
  const NodeId targets[] = {*goal};
  const auto path = roadmap.shortestPathToAny(*start, targets, {}, Deadline::never());
  ASSERT_TRUE(path);
  EXPECT_TRUE(carLike(*path, settings.turning_radius));
  EXPECT_TRUE(pathValid(roadmap, *path));
  const Path shorter = shortcut(roadmap, *path, {}, 100, 5);
  EXPECT_TRUE(carLike(shorter, settings.turning_radius));
  EXPECT_TRUE(pathValid(roadmap, shorter));
  EXPECT_LE(shorter.length, path->length + 1e-6);
}

TEST(PathProcessingTest, TimeParameterisationRespectsSpeedLimits) {
  Path path;
  path.waypoints = {{0, 0, 0}, {1, 0, 0}, {1, 0, 1.0}, {2, 0, 1.0}};
  const auto timed = timeParameterize(path, 0.5, 0.25, 10.0);
  ASSERT_EQ(timed.size(), 4u);
  EXPECT_DOUBLE_EQ(timed[0].t, 10.0);
  EXPECT_DOUBLE_EQ(timed[1].t, 12.0);  // 1 m at 0.5 m/s
  EXPECT_DOUBLE_EQ(timed[2].t, 16.0);  // 1 rad at 0.25 rad/s
  EXPECT_DOUBLE_EQ(timed[3].t, 18.0);
  EXPECT_EQ(timed[3].pose, path.waypoints[3]);
}

}  // namespace
}  // namespace asymov::roadmap
