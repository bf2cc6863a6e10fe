// Tests of roadmap growth: validity, cycles, coverage, reproducibility, node insertion.
#include "asymov/roadmap/roadmap.h"

#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>

#include "test_scenes.h"

namespace asymov::roadmap {
namespace {

using testing::makeWorld;
using testing::openRoom;
using testing::settingsFor;
using testing::twoRooms;

TEST(RoadmapTest, GrowthGivesStaticallyValidNodesAndEdges) {
  const auto scene = twoRooms();
  const auto world = makeWorld(scene);
  Roadmap roadmap(world, world->robotBody("r"), RoadmapType::kTransit, settingsFor(scene, "r"));
  const int added = roadmap.extend(200, Deadline::in(std::chrono::seconds(20)));
  EXPECT_GT(added, 10);
  EXPECT_EQ(roadmap.numNodes(), static_cast<std::size_t>(added));
  for (NodeId n = 0; n < static_cast<NodeId>(roadmap.numNodes()); ++n)
    ASSERT_TRUE(world->isStaticValid(roadmap.body(), roadmap.node(n)));
  for (EdgeId e = 0; e < static_cast<EdgeId>(roadmap.numEdges()); ++e) {
    const auto& edge = roadmap.edges()[static_cast<std::size_t>(e)];
    EXPECT_LE(edge.length, roadmap.settings().connection_radius + 1e-9);
    for (const auto& p : roadmap.edgePoses(e, edge.a)) ASSERT_TRUE(world->isStaticValid(roadmap.body(), p));
  }
  // Both rooms covered and joined through the door.
  EXPECT_EQ(roadmap.numComponents(), 1);
}

TEST(RoadmapTest, GraphHasCyclesNotATree) {
  const auto scene = openRoom();
  const auto world = makeWorld(scene);
  Roadmap roadmap(world, world->robotBody("r"), RoadmapType::kTransit, settingsFor(scene, "r"));
  roadmap.extend(300, Deadline::in(std::chrono::seconds(20)));
  // Cycle rank E - V + C: 0 for a forest.
  const long cycle_rank =
      static_cast<long>(roadmap.numEdges()) - static_cast<long>(roadmap.numNodes()) + roadmap.numComponents();
  EXPECT_GT(cycle_rank, 5) << roadmap.numNodes() << " nodes, " << roadmap.numEdges() << " edges";
}

TEST(RoadmapTest, SameSeedSameRoadmapOtherSeedOtherRoadmap) {
  const auto scene = twoRooms();
  const auto world = makeWorld(scene);
  const BodyId body = world->robotBody("r");
  Roadmap a(world, body, RoadmapType::kTransit, settingsFor(scene, "r", 42));
  Roadmap b(world, body, RoadmapType::kTransit, settingsFor(scene, "r", 42));
  Roadmap c(world, body, RoadmapType::kTransit, settingsFor(scene, "r", 43));
  a.extend(60, Deadline::never());
  b.extend(30, Deadline::never());
  b.extend(30, Deadline::never());
  c.extend(60, Deadline::never());
  ASSERT_EQ(a.numNodes(), b.numNodes());
  ASSERT_EQ(a.numEdges(), b.numEdges());
  for (NodeId n = 0; n < static_cast<NodeId>(a.numNodes()); ++n) EXPECT_EQ(a.node(n), b.node(n));
  for (std::size_t e = 0; e < a.numEdges(); ++e) {
    EXPECT_EQ(a.edges()[e].a, b.edges()[e].a);
    EXPECT_EQ(a.edges()[e].b, b.edges()[e].b);
  }
  ASSERT_GT(c.numNodes(), 0u);
  EXPECT_FALSE(a.node(0) == c.node(0));
}

TEST(RoadmapTest, ExpiredDeadlineAddsNothing) {
  const auto scene = openRoom();
  const auto world = makeWorld(scene);
  Roadmap roadmap(world, world->robotBody("r"), RoadmapType::kTransit, settingsFor(scene, "r"));
  CancelToken token;
  token.cancel();
  EXPECT_EQ(roadmap.extend(100, Deadline(Clock::time_point::max(), token)), 0);
  EXPECT_EQ(roadmap.numNodes(), 0u);
}

TEST(RoadmapTest, CoverageCriterionStopsGrowthInAnOpenRoom) {
  const auto scene = openRoom();
  const auto world = makeWorld(scene);
  auto settings = settingsFor(scene, "r");
  settings.max_consecutive_failures = 100;
  Roadmap roadmap(world, world->robotBody("r"), RoadmapType::kTransit, settings);
  const int added = roadmap.extend(100000, Deadline::in(std::chrono::seconds(30)));
  // A visibility roadmap of a 10 x 10 room with 3 m visibility stays small.
  EXPECT_LT(added, 2000);
  EXPECT_GT(added, 5);
  EXPECT_EQ(roadmap.numComponents(), 1);
}

TEST(RoadmapTest, AddNodeInsertsConnectsAndDeduplicates) {
  const auto scene = openRoom();
  const auto world = makeWorld(scene);
  Roadmap roadmap(world, world->robotBody("r"), RoadmapType::kTransit, settingsFor(scene, "r"));
  roadmap.extend(50, Deadline::never());
  const std::size_t before = roadmap.numNodes();
  const auto id = roadmap.addNode({5.0, 5.0, 0.3});
  ASSERT_TRUE(id.has_value());
  EXPECT_EQ(roadmap.numNodes(), before + 1);
  EXPECT_FALSE(roadmap.neighbours(*id).empty());
  const auto again = roadmap.addNode({5.0, 5.0, 0.3});
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(*again, *id);
  EXPECT_EQ(roadmap.numNodes(), before + 1);
  // Inside the pillar, or outside the bounds: rejected.
  EXPECT_FALSE(roadmap.addNode({8.0, 8.0, 0.0}).has_value());
  EXPECT_FALSE(roadmap.addNode({-1.0, 5.0, 0.0}).has_value());
  EXPECT_EQ(roadmap.numNodes(), before + 1);
  const auto near = roadmap.nodesNear({5.0, 5.0, 0.3}, 0.5);
  ASSERT_FALSE(near.empty());
  EXPECT_EQ(near.front(), *id);
}

TEST(RoadmapTest, AddNodeIntoEmptyRoadmapGivesAnIsolatedNode) {
  const auto scene = twoRooms();
  const auto world = makeWorld(scene);
  Roadmap roadmap(world, world->robotBody("r"), RoadmapType::kTransit, settingsFor(scene, "r"));
  const auto a = roadmap.addNode({2.0, 1.0, 0.0});
  const auto b = roadmap.addNode({10.0, 1.0, 0.0});  // other room, the straight line hits the wall
  ASSERT_TRUE(a && b);
  EXPECT_FALSE(roadmap.sameComponent(*a, *b));
  EXPECT_EQ(roadmap.numComponents(), 2);
}

TEST(RoadmapTest, TransferRoadmapOfTheComposedBody) {
  const auto scene = twoRooms();
  const auto world = makeWorld(scene);
  const BodyId composed = world->composedBody("r", "o");
  ASSERT_NE(composed, geometry::kNoBody);
  Roadmap roadmap(world, composed, RoadmapType::kTransfer, settingsFor(scene, "r"));
  roadmap.extend(100, Deadline::in(std::chrono::seconds(20)));
  EXPECT_EQ(roadmap.type(), RoadmapType::kTransfer);
  EXPECT_GT(roadmap.numNodes(), 5u);
  for (NodeId n = 0; n < static_cast<NodeId>(roadmap.numNodes()); ++n)
    ASSERT_TRUE(world->isStaticValid(composed, roadmap.node(n)));
}

}  // namespace
}  // namespace asymov::roadmap

namespace asymov::roadmap {
namespace {

// Nearest-neighbour answers do not depend on GNAT's pivots (OMPL's process-wide seed): among nodes
// at the same distance (a lattice here, like corridor nodes and packed placements) the lowest ids
// come first, so two roadmaps with the same nodes answer alike and a search is reproducible.
TEST(RoadmapTest, NearestNeighboursAtEqualDistancesAreOrderedById) {
  const auto scene = testing::openRoom();
  const auto world = testing::makeWorld(scene);
  auto settings = testing::settingsFor(scene, "r");
  Roadmap a(world, world->robotBody("r"), RoadmapType::kTransit, settings);
  Roadmap b(world, world->robotBody("r"), RoadmapType::kTransit, settings);
  for (Roadmap* map : {&a, &b}) {
    for (int i = 0; i < 16; ++i) {
      for (int j = 0; j < 16; ++j) map->addNode(geometry::Pose2{1.0 + 0.4 * i, 0.8 + 0.4 * j, 0.0});
    }
  }
  ASSERT_EQ(a.numNodes(), b.numNodes());
  ASSERT_GT(a.numNodes(), 200u);
  int ties = 0;
  for (int i = 0; i < 15; ++i) {
    for (int j = 0; j < 15; ++j) {
      const geometry::Pose2 q{1.2 + 0.4 * i, 1.0 + 0.4 * j, 0.0};  // a cell centre: 4 nodes at one distance
      for (std::size_t k : {1u, 2u, 3u, 6u}) {
        const auto na = a.nearestK(q, k);
        ASSERT_EQ(na, b.nearestK(q, k));
        ASSERT_EQ(na.size(), k);
        for (std::size_t m = 1; m < na.size(); ++m) {
          const double d0 = a.distanceTo(q, na[m - 1]), d1 = a.distanceTo(q, na[m]);
          ASSERT_LE(d0, d1);
          if (d0 == d1) {
            ++ties;
            ASSERT_LT(na[m - 1], na[m]);
          }
        }
        // The k nearest are the k lowest ids among the nearest distances: every node not returned is
        // further away, or as far with a higher id.
        const double dk = a.distanceTo(q, na.back());
        for (NodeId n = 0; n < static_cast<NodeId>(a.numNodes()); ++n) {
          if (std::find(na.begin(), na.end(), n) != na.end()) continue;
          const double d = a.distanceTo(q, n);
          ASSERT_TRUE(d > dk || (d == dk && n > na.back())) << "node " << n;
        }
      }
      EXPECT_EQ(a.nearestNode(q), b.nearestNode(q));
      EXPECT_EQ(a.nodesNear(q, 0.5), b.nodesNear(q, 0.5));
    }
  }
  EXPECT_GT(ties, 100);
}

}  // namespace
}  // namespace asymov::roadmap
