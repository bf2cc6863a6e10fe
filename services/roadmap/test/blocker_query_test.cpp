// Tests of the blocker queries: the path crossing the fewest movable bodies (fewestBlockersPath) and
// the minimum-removal lattice corridor (addRemovalCorridor) on a wall of movable pallets.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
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

// An open room, a roadmap of the robot, a start west and a goal east of the wall's place.
class BlockerQueryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    roadmap_.extend(150, Deadline::never());
    const auto start = roadmap_.addNode({2.0, 5.0, 0.0});
    const auto goal = roadmap_.addNode({8.0, 5.0, 0.0});
    ASSERT_TRUE(start && goal);
    start_ = *start;
    targets_ = {*goal};
  }
  geometry::Scene scene_ = openRoom();
  std::shared_ptr<const geometry::CollisionWorld> world_ = makeWorld(scene_);
  Roadmap roadmap_{world_, world_->robotBody("r"), RoadmapType::kTransit, settingsFor(scene_, "r")};
  NodeId start_ = -1;
  std::vector<NodeId> targets_;
};

TEST_F(BlockerQueryTest, TheLatticeCorridorNeedsOneRowOfTheWallRemoved) {
  const auto wall = palletWall(world_->objectBody("o"));
  ASSERT_FALSE(roadmap_.shortestPathToAny(start_, targets_, wall, Deadline::never()));
  const std::vector<double> penalty(wall.size(), 20.0);

  const auto corridor = roadmap_.addRemovalCorridor(start_, targets_, {}, wall, penalty, Deadline::never());
  EXPECT_GT(corridor.inserted, 0);
  EXPECT_EQ(corridor.blockers, 2);  // one pallet per column
  const auto blocked = roadmap_.fewestBlockersPath(start_, targets_, {}, wall, penalty, Deadline::never());
  ASSERT_TRUE(blocked);
  ASSERT_EQ(blocked->blockers.size(), 2u);
  const PlacedBody& first = wall[blocked->blockers[0]];
  const PlacedBody& second = wall[blocked->blockers[1]];
  EXPECT_NE(first.pose.x, second.pose.x);  // one per column...
  EXPECT_EQ(first.pose.y, second.pose.y);  // ...of the same row
  EXPECT_EQ(blocked->path.nodes.front(), start_);
  EXPECT_EQ(blocked->path.nodes.back(), targets_.front());

  // Without those two pallets the way is free, and the roadmap has it.
  std::vector<PlacedBody> rest;
  for (std::size_t i = 0; i < wall.size(); ++i) {
    if (std::find(blocked->blockers.begin(), blocked->blockers.end(), i) == blocked->blockers.end())
      rest.push_back(wall[i]);
  }
  const auto through = roadmap_.shortestPathToAny(start_, targets_, rest, Deadline::never());
  ASSERT_TRUE(through);
  EXPECT_TRUE(pathValid(roadmap_, *through, rest));
}

TEST_F(BlockerQueryTest, AFreeWayIsFoundWithNoBlockers) {
  auto wall = palletWall(world_->objectBody("o"));
  wall.erase(wall.begin() + 15);  // x = 5.4, y = 5.5
  wall.erase(wall.begin() + 5);   // x = 4.6, y = 5.5: row 5 is open
  const std::vector<double> penalty(wall.size(), 20.0);
  const auto corridor = roadmap_.addRemovalCorridor(start_, targets_, {}, wall, penalty, Deadline::never());
  EXPECT_EQ(corridor.blockers, 0);
  const auto blocked = roadmap_.fewestBlockersPath(start_, targets_, {}, wall, penalty, Deadline::never());
  ASSERT_TRUE(blocked);
  EXPECT_TRUE(blocked->blockers.empty());
  const auto path = roadmap_.shortestPathToAny(start_, targets_, wall, Deadline::never());
  ASSERT_TRUE(path);
  EXPECT_TRUE(pathValid(roadmap_, *path, wall));
}

TEST_F(BlockerQueryTest, FixedBodiesAreNeverCrossed) {
  const auto wall = palletWall(world_->objectBody("o"));
  // The whole wall fixed: no way at all.
  EXPECT_FALSE(roadmap_.fewestBlockersPath(start_, targets_, wall, {}, {}, Deadline::never()));
  EXPECT_EQ(roadmap_.addRemovalCorridor(start_, targets_, wall, {}, {}, Deadline::never()).inserted, 0);
}

}  // namespace
}  // namespace asymov::roadmap
