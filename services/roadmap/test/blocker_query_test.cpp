// Tests of the blocker queries: the path crossing the fewest movable bodies (fewestBlockersPath) and
// the minimum-removal lattice corridor (addRemovalCorridor) on a wall of movable pallets.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "asymov/roadmap/roadmap.h"
#include "test_scenes.h"

namespace asymov::roadmap {
namespace {

using geometry::PlacedBody;
using testing::makeWorld;
using testing::openRoom;
using testing::pathValid;
using testing::settingsFor;

// Two columns (x = 4.6 and 5.4) of 0.6 m pallets, rows 1 m apart from y = 0.5 to 9.5: every gap
// (0.4 m between rows, 0.2 m between columns and to the walls) is narrower than the 0.5 m robot.
std::vector<PlacedBody> palletWall(BodyId pallet) {
  std::vector<PlacedBody> wall;
  for (double x : {4.6, 5.4}) {
    for (int row = 0; row < 10; ++row) wall.push_back({pallet, {x, 0.5 + row, 0.0}});
  }
  return wall;
}

TEST(BlockerQueryTest, TheLatticeCorridorNeedsOneRowOfTheWallRemoved) {
  const auto scene = openRoom();
  const auto world = makeWorld(scene);
  Roadmap roadmap(world, world->robotBody("r"), RoadmapType::kTransit, settingsFor(scene, "r"));
  roadmap.extend(150, Deadline::never());
  const auto start = roadmap.addNode({2.0, 5.0, 0.0});
  const auto goal = roadmap.addNode({8.0, 5.0, 0.0});
  ASSERT_TRUE(start && goal);
  const NodeId targets[] = {*goal};
  const auto wall = palletWall(world->objectBody("o"));
  ASSERT_FALSE(roadmap.shortestPathToAny(*start, targets, wall, Deadline::never()));
  const std::vector<double> penalty(wall.size(), 20.0);

  const auto corridor = roadmap.addRemovalCorridor(*start, targets, {}, wall, penalty, Deadline::never());
  EXPECT_GT(corridor.inserted, 0);
  EXPECT_EQ(corridor.blockers, 2);  // one pallet per column
  const auto blocked = roadmap.fewestBlockersPath(*start, targets, {}, wall, penalty, Deadline::never());
  ASSERT_TRUE(blocked);
  ASSERT_EQ(blocked->blockers.size(), 2u);
  const PlacedBody& first = wall[blocked->blockers[0]];
  const PlacedBody& second = wall[blocked->blockers[1]];
  EXPECT_NE(first.pose.x, second.pose.x);  // one per column...
  EXPECT_EQ(first.pose.y, second.pose.y);  // ...of the same row
  EXPECT_EQ(blocked->path.nodes.front(), *start);
  EXPECT_EQ(blocked->path.nodes.back(), *goal);

  // Without those two pallets the way is free, and the roadmap has it.
  std::vector<PlacedBody> rest;
  for (std::size_t i = 0; i < wall.size(); ++i) {
    if (std::find(blocked->blockers.begin(), blocked->blockers.end(), i) == blocked->blockers.end()) rest.push_back(wall[i]);
  }
  const auto through = roadmap.shortestPathToAny(*start, targets, rest, Deadline::never());
  ASSERT_TRUE(through);
  EXPECT_TRUE(pathValid(roadmap, *through, rest));
}

TEST(BlockerQueryTest, AFreeWayIsFoundWithNoBlockers) {
  const auto scene = openRoom();
  const auto world = makeWorld(scene);
  Roadmap roadmap(world, world->robotBody("r"), RoadmapType::kTransit, settingsFor(scene, "r"));
  roadmap.extend(150, Deadline::never());
  const auto start = roadmap.addNode({2.0, 5.0, 0.0});
  const auto goal = roadmap.addNode({8.0, 5.0, 0.0});
  ASSERT_TRUE(start && goal);
  const NodeId targets[] = {*goal};
  auto wall = palletWall(world->objectBody("o"));
  wall.erase(wall.begin() + 15);  // x = 5.4, y = 5.5
  wall.erase(wall.begin() + 5);   // x = 4.6, y = 5.5: row 5 is open
  const std::vector<double> penalty(wall.size(), 20.0);
  const auto corridor = roadmap.addRemovalCorridor(*start, targets, {}, wall, penalty, Deadline::never());
  EXPECT_EQ(corridor.blockers, 0);
  const auto blocked = roadmap.fewestBlockersPath(*start, targets, {}, wall, penalty, Deadline::never());
  ASSERT_TRUE(blocked);
  EXPECT_TRUE(blocked->blockers.empty());
  const auto path = roadmap.shortestPathToAny(*start, targets, wall, Deadline::never());
  ASSERT_TRUE(path);
  EXPECT_TRUE(pathValid(roadmap, *path, wall));
}

TEST(BlockerQueryTest, FixedBodiesAreNeverCrossed) {
  const auto scene = openRoom();
  const auto world = makeWorld(scene);
  Roadmap roadmap(world, world->robotBody("r"), RoadmapType::kTransit, settingsFor(scene, "r"));
  roadmap.extend(150, Deadline::never());
  const auto start = roadmap.addNode({2.0, 5.0, 0.0});
  const auto goal = roadmap.addNode({8.0, 5.0, 0.0});
  ASSERT_TRUE(start && goal);
  const NodeId targets[] = {*goal};
  const auto wall = palletWall(world->objectBody("o"));
  // The whole wall fixed: no way at all.
  EXPECT_FALSE(roadmap.fewestBlockersPath(*start, targets, wall, {}, {}, Deadline::never()));
  EXPECT_EQ(roadmap.addRemovalCorridor(*start, targets, wall, {}, {}, Deadline::never()).inserted, 0);
}

}  // namespace
}  // namespace asymov::roadmap
