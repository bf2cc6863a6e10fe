// Tests of roadmap queries: success rate of random queries, shortest path to any target, lazy
// validation against other bodies (detours and failures), the check cache, concurrent queries.
#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <thread>

#include "asymov/roadmap/roadmap.h"
#include "test_scenes.h"

namespace asymov::roadmap {
namespace {

using geometry::PlacedBody;
using testing::makeWorld;
using testing::openRoom;
using testing::pathValid;
using testing::settingsFor;
using testing::twoRooms;

Pose2 randomFreePose(const geometry::CollisionWorld& world, BodyId body, ompl::RNG& rng) {
  const auto& b = world.bounds();
  while (true) {
    const Pose2 p{rng.uniformReal(b.xmin, b.xmax), rng.uniformReal(b.ymin, b.ymax),
                  rng.uniformReal(-M_PI, M_PI)};
    if (world.isStaticValid(body, p)) return p;
  }
}

double successRate(const geometry::Scene& scene, std::uint64_t seed, int queries) {
  const auto world = makeWorld(scene);
  const BodyId body = world->robotBody("r");
  Roadmap roadmap(world, body, RoadmapType::kTransit, settingsFor(scene, "r", seed));
  roadmap.extend(400, Deadline::in(std::chrono::seconds(30)));
  ompl::RNG rng(static_cast<std::uint_fast32_t>(seed + 1000));
  int solved = 0;
  for (int i = 0; i < queries; ++i) {
    const auto a = roadmap.addNode(randomFreePose(*world, body, rng));
    const auto b = roadmap.addNode(randomFreePose(*world, body, rng));
    if (!a || !b) continue;
    const NodeId targets[] = {*b};
    const auto path = roadmap.shortestPathToAny(*a, targets, {}, Deadline::in(std::chrono::seconds(5)));
    if (!path) continue;
    EXPECT_EQ(path->nodes.front(), *a);
    EXPECT_EQ(path->nodes.back(), *b);
    EXPECT_TRUE(pathValid(roadmap, *path));
    ++solved;
  }
  return static_cast<double>(solved) / queries;
}

TEST(QueryTest, AtLeast97PercentOfRandomQueriesAnsweredInAnOpenRoom) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const double rate = successRate(openRoom(), seed, 100);
    EXPECT_GE(rate, 0.97) << "seed " << seed;
  }
}

TEST(QueryTest, AtLeast97PercentOfRandomQueriesAnsweredThroughADoor) {
  const double rate = successRate(twoRooms(), 5, 100);
  EXPECT_GE(rate, 0.97);
}

TEST(QueryTest, ShortestToAnyPicksTheNearerTarget) {
  const auto scene = openRoom();
  const auto world = makeWorld(scene);
  Roadmap roadmap(world, world->robotBody("r"), RoadmapType::kTransit, settingsFor(scene, "r"));
  roadmap.extend(200, Deadline::never());
  const auto start = roadmap.addNode({1.5, 5.0, 0.0});
  const auto near = roadmap.addNode({4.0, 5.0, 0.0});
  const auto far = roadmap.addNode({9.0, 2.0, 0.0});
  ASSERT_TRUE(start && near && far);
  const NodeId both[] = {*far, *near};
  const auto path = roadmap.shortestPathToAny(*start, both, {}, Deadline::never());
  ASSERT_TRUE(path);
  EXPECT_EQ(path->nodes.back(), *near);
  const NodeId only_far[] = {*far};
  const auto far_path = roadmap.shortestPathToAny(*start, only_far, {}, Deadline::never());
  ASSERT_TRUE(far_path);
  EXPECT_EQ(far_path->nodes.back(), *far);
  EXPECT_LT(path->length, far_path->length);
  // A start that is itself a target: a one-node path.
  const NodeId self[] = {*start};
  const auto trivial = roadmap.shortestPathToAny(*start, self, {}, Deadline::never());
  ASSERT_TRUE(trivial);
  EXPECT_EQ(trivial->nodes.size(), 1u);
  EXPECT_EQ(trivial->length, 0.0);
}

TEST(QueryTest, BlockedByAnotherBodyGoesAroundIt) {
  const auto scene = openRoom();
  const auto world = makeWorld(scene);
  Roadmap roadmap(world, world->robotBody("r"), RoadmapType::kTransit, settingsFor(scene, "r"));
  roadmap.extend(300, Deadline::never());
  const auto start = roadmap.addNode({1.5, 5.0, 0.0});
  const auto goal = roadmap.addNode({8.5, 5.0, 0.0});
  ASSERT_TRUE(start && goal);
  const NodeId targets[] = {*goal};
  const auto free_path = roadmap.shortestPathToAny(*start, targets, {}, Deadline::never());
  ASSERT_TRUE(free_path);
  // Put the object on the free path's middle waypoint.
  const Pose2 middle = free_path->waypoints[free_path->waypoints.size() / 2];
  const PlacedBody others[] = {{world->objectBody("o"), {middle.x, middle.y, 0.0}}};
  ASSERT_FALSE(pathValid(roadmap, *free_path, others));
  QueryStats stats;
  const auto detour = roadmap.shortestPathToAny(*start, targets, others, Deadline::never(), &stats);
  ASSERT_TRUE(detour);
  EXPECT_TRUE(pathValid(roadmap, *detour, others));
  EXPECT_GT(stats.edges_rejected + stats.nodes_rejected, 0);
  EXPECT_GT(stats.collision_checks, 0u);
  EXPECT_GE(detour->length, free_path->length);
}

TEST(QueryTest, BlockedDoorMakesTheQueryFail) {
  const auto scene = twoRooms();
  const auto world = makeWorld(scene);
  Roadmap roadmap(world, world->robotBody("r"), RoadmapType::kTransit, settingsFor(scene, "r"));
  roadmap.extend(300, Deadline::in(std::chrono::seconds(20)));
  const auto start = roadmap.addNode({2.0, 3.0, 0.0});
  const auto goal = roadmap.addNode({10.0, 3.0, 0.0});
  ASSERT_TRUE(start && goal);
  ASSERT_TRUE(roadmap.sameComponent(*start, *goal));
  const NodeId targets[] = {*goal};
  ASSERT_TRUE(roadmap.shortestPathToAny(*start, targets, {}, Deadline::never()));
  // The object fills the door opening (1.2 m wide, object 0.6 m: the robot cannot squeeze by).
  const PlacedBody others[] = {{world->objectBody("o"), {6.0, 3.0, 0.0}}};
  QueryStats stats;
  EXPECT_FALSE(roadmap.shortestPathToAny(*start, targets, others, Deadline::never(), &stats));
  EXPECT_GT(stats.edges_rejected + stats.nodes_rejected, 0);
  EXPECT_FALSE(stats.deadline_hit);
}

TEST(QueryTest, SecondIdenticalQueryIsAnsweredFromTheCache) {
  const auto scene = openRoom();
  const auto world = makeWorld(scene);
  Roadmap roadmap(world, world->robotBody("r"), RoadmapType::kTransit, settingsFor(scene, "r"));
  roadmap.extend(200, Deadline::never());
  const auto start = roadmap.addNode({1.5, 5.0, 0.0});
  const auto goal = roadmap.addNode({8.5, 5.0, 0.0});
  ASSERT_TRUE(start && goal);
  const NodeId targets[] = {*goal};
  const PlacedBody others[] = {{world->objectBody("o"), {5.0, 5.0, 0.0}}};
  QueryStats first, second;
  const auto p1 = roadmap.shortestPathToAny(*start, targets, others, Deadline::never(), &first);
  const auto p2 = roadmap.shortestPathToAny(*start, targets, others, Deadline::never(), &second);
  ASSERT_TRUE(p1 && p2);
  EXPECT_EQ(p1->nodes, p2->nodes);
  EXPECT_GT(first.collision_checks, 0u);
  EXPECT_EQ(second.collision_checks, 0u);
  EXPECT_GT(second.cache_hits, 0);
  EXPECT_GT(roadmap.cacheSize(), 0u);
}

TEST(QueryTest, ConcurrentQueriesGiveTheSerialAnswers) {
  const auto scene = openRoom();
  const auto world = makeWorld(scene);
  Roadmap roadmap(world, world->robotBody("r"), RoadmapType::kTransit, settingsFor(scene, "r"));
  roadmap.extend(200, Deadline::never());
  std::vector<std::pair<NodeId, NodeId>> queries;
  ompl::RNG rng(11);
  for (int i = 0; i < 20; ++i) {
    const auto a = roadmap.addNode(randomFreePose(*world, roadmap.body(), rng));
    const auto b = roadmap.addNode(randomFreePose(*world, roadmap.body(), rng));
    if (a && b) queries.emplace_back(*a, *b);
  }
  const PlacedBody others[] = {{world->objectBody("o"), {5.0, 5.0, 0.3}}};
  auto run = [&](std::size_t i) {
    const NodeId targets[] = {queries[i].second};
    auto p = roadmap.shortestPathToAny(queries[i].first, targets, others, Deadline::never());
    return p ? p->nodes : std::vector<NodeId>{};
  };
  std::vector<std::vector<NodeId>> parallel(queries.size());
  std::thread worker([&] {
    for (std::size_t i = 0; i < queries.size(); i += 2) parallel[i] = run(i);
  });
  for (std::size_t i = 1; i < queries.size(); i += 2) parallel[i] = run(i);
  worker.join();
  for (std::size_t i = 0; i < queries.size(); ++i) EXPECT_EQ(parallel[i], run(i)) << "query " << i;
}

TEST(QueryTest, GraspOverlapAllowedOnlyForListedBodies) {
  const auto scene = openRoom();
  const auto world = makeWorld(scene);
  Roadmap roadmap(world, world->robotBody("r"), RoadmapType::kTransit, settingsFor(scene, "r"));
  // The robot with its forks under the pallet: the grasp pose itself.
  const auto grasp_node = roadmap.addNode({3.0, 3.0, 0.0});
  ASSERT_TRUE(grasp_node);
  const BodyId object = world->objectBody("o");
  const PlacedBody others[] = {{object, {3.75, 3.0, 0.0}}};
  EXPECT_FALSE(roadmap.nodeFreeOf(*grasp_node, others));
  const BodyId allowed[] = {object};
  EXPECT_TRUE(roadmap.nodeFreeOf(*grasp_node, others, allowed));
}

}  // namespace
}  // namespace asymov::roadmap
