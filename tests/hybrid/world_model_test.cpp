// WorldModel's roadmaps: composed robots of identical geometry share one transfer roadmap; different
// robots or differently shaped objects do not; growth through one composite serves all of them.
#include <gtest/gtest.h>

#include "test_support.h"

namespace asymov::hybrid {
namespace {

using testing::loadModel;
using testing::source;

std::unique_ptr<testing::Loaded> loadProblem(const std::string& name, bool share) {
  const std::string dir = source("problems/" + name + "/");
  auto l = loadModel(dir + "scene.yaml", dir + "domain.pddl", dir + "problem.pddl");
  if (l == nullptr) return l;
  WorldSettings ws;
  ws.share_roadmaps = share;
  l->model = std::make_unique<WorldModel>(l->scene, l->world, l->task, l->binding, ws);
  return l;
}

TEST(WorldModelRoadmaps, OneRobotHoldingIdenticalBoxesSharesOneTransferRoadmap) {
  auto l = loadProblem("b3", /*share=*/true);  // twelve 0.8 m boxes, each graspable by f1 and by f2
  ASSERT_NE(l, nullptr);
  WorldModel& m = *l->model;
  // Named after the first composite in name order.
  EXPECT_EQ(m.roadmapKey("f1-red1"), "f1-blue1");
  EXPECT_EQ(m.roadmapKey("f1-green3"), "f1-blue1");
  EXPECT_EQ(m.roadmapKey("f2-red1"), "f2-blue1");  // another robot (grasp 1.25 m): its own
  EXPECT_EQ(m.roadmapKey("f1"), "f1");             // robots alone keep theirs
  const Deadline d = Deadline::never();
  roadmap::Roadmap& red = m.roadmapOf("f1-red1", d);
  EXPECT_EQ(&red, &m.roadmapOf("f1-green2", d));
  EXPECT_NE(&red, &m.roadmapOf("f2-green2", d));
  EXPECT_EQ(m.roadmapCount(), 2u);
  EXPECT_TRUE(m.hasRoadmap("f1-blue3"));
  // The shared roadmap is f1-blue1's: the same nodes as f1-blue1 alone would get.
  auto alone = loadProblem("b3", /*share=*/false);
  ASSERT_NE(alone, nullptr);
  roadmap::Roadmap& own = alone->model->roadmapOf("f1-blue1", d);
  ASSERT_EQ(red.numNodes(), own.numNodes());
  for (roadmap::NodeId i = 0; i < static_cast<roadmap::NodeId>(own.numNodes()); ++i) {
    EXPECT_EQ(red.node(i).x, own.node(i).x);
    EXPECT_EQ(red.node(i).y, own.node(i).y);
  }
  // Learning for one composite grows the roadmap of all.
  const std::size_t before = red.numNodes();
  const int version = m.roadmapVersion();
  EXPECT_GT(m.grow("f1-green3", 20, d), 0);
  EXPECT_GT(m.roadmapOf("f1-blue2", d).numNodes(), before);
  EXPECT_GT(m.roadmapVersion(), version);
  EXPECT_EQ(m.totalNodes(), red.numNodes() + m.roadmapOf("f2-red6", d).numNodes());
}

TEST(WorldModelRoadmaps, DifferentObjectShapesKeepTheirOwnRoadmaps) {
  auto l = loadProblem("b2", /*share=*/true);  // two 0.8 m payloads, eighteen 0.6 m crates, one robot
  ASSERT_NE(l, nullptr);
  WorldModel& m = *l->model;
  EXPECT_EQ(m.roadmapKey("f1-payload2"), "f1-payload1");
  EXPECT_EQ(m.roadmapKey("f1-c36"), "f1-c11");
  EXPECT_NE(m.roadmapKey("f1-c11"), m.roadmapKey("f1-payload1"));
}

TEST(WorldModelRoadmaps, WithoutSharingEveryCompositeHasItsOwn) {
  auto l = loadProblem("b3", /*share=*/false);
  ASSERT_NE(l, nullptr);
  WorldModel& m = *l->model;
  EXPECT_EQ(m.roadmapKey("f1-red1"), "f1-red1");
  const Deadline d = Deadline::never();
  EXPECT_NE(&m.roadmapOf("f1-red1", d), &m.roadmapOf("f1-blue1", d));
  EXPECT_EQ(m.roadmapCount(), 2u);
}

}  // namespace
}  // namespace asymov::hybrid
