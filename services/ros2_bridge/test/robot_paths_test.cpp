// robotPaths, solvedResult, topic names and the DDS conversions (no DDS traffic).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "asymov/ros2/messages.h"
#include "asymov/ros2/topics.h"
#include "internal/dds_conversions.h"

namespace asymov::ros2 {
namespace {

plan::PlanFile twoRobotPlan() {
  plan::PlanFile plan;
  plan::BodyInfo f1{"f1", "robot", {}, {1.0, 2.0, 0.0}, {6.0, 2.0, 0.0}};
  plan::BodyInfo f2{"f2", "robot", {}, {9.0, 9.0, M_PI / 2}, {9.0, 9.0, M_PI / 2}};
  plan::BodyInfo box{"box", "object", {}, {3.0, 2.0, 0.0}, {6.5, 2.0, 0.0}};
  plan.bodies = {f1, box, f2};
  plan::PlanAction go1{0, "(goto f1 a b ti)", "goto", 0.0, 2.0, {}, "", ""};
  go1.motions.push_back({"f1", "f1", {}, {{0.0, 1.0, 2.0, 0.0}, {1.0, 2.0, 2.0, 0.0}, {2.0, 2.5, 2.0, 0.0}}});
  plan::PlanAction grasp{1, "(grasp f1 box b c)", "grasp", 2.0, 2.5, {}, "f1", "box"};
  plan::PlanAction go2{2, "(goto f1-box c d ta)", "goto", 2.5, 4.5, {}, "", ""};
  go2.motions.push_back({"f1-box", "f1", {"box"}, {{2.5, 2.5, 2.0, 0.0}, {4.5, 6.0, 2.0, 0.25}}});
  plan.actions = {go1, grasp, go2};
  return plan;
}

TEST(RobotPaths, OnePathPerRobotInTimeOrderIncludingCarriedMotions) {
  auto paths = robotPaths(twoRobotPlan());
  ASSERT_EQ(paths.size(), 2U);
  EXPECT_EQ(paths[0].robot, "f1");
  // t=0 waypoint replaces the initial pose; 1.0, 2.0, then the carrying motion (2.5, 4.5).
  ASSERT_EQ(paths[0].poses.size(), 5U);
  EXPECT_EQ(paths[0].poses[0], (TimedPose{0.0, 1.0, 2.0, 0.0}));
  EXPECT_DOUBLE_EQ(paths[0].poses[3].t, 2.5);
  EXPECT_EQ(paths[0].poses[4], (TimedPose{4.5, 6.0, 2.0, 0.25}));
  for (std::size_t i = 1; i < paths[0].poses.size(); ++i)
    EXPECT_GT(paths[0].poses[i].t, paths[0].poses[i - 1].t);
  // f2 never moves: its initial pose only.
  EXPECT_EQ(paths[1].robot, "f2");
  ASSERT_EQ(paths[1].poses.size(), 1U);
  EXPECT_EQ(paths[1].poses[0], (TimedPose{0.0, 9.0, 9.0, M_PI / 2}));
}

TEST(RobotPaths, SolvedResultCarriesThePlanJsonAndThePaths) {
  auto result = solvedResult("req-1", twoRobotPlan());
  EXPECT_EQ(result.correlation_id, "req-1");
  EXPECT_EQ(result.exit_code, 0);
  auto doc = nlohmann::json::parse(result.plan_json);
  ASSERT_TRUE(doc.contains("actions"));
  EXPECT_EQ(doc["actions"].size(), 3U);
  EXPECT_EQ(result.paths.size(), 2U);
}

TEST(Topics, RosNames) {
  EXPECT_EQ(robotPathTopic("f1"), "rt/asymov/f1/path");
  EXPECT_EQ(robotPathTopic("fork-lift 2"), "rt/asymov/fork_lift_2/path");
  EXPECT_EQ(robotPathTopic("2d"), "rt/asymov/_2d/path");
  EXPECT_EQ(rosTopicName(kPlanResultTopic), "/asymov/plan_result");
  EXPECT_EQ(rosTopicName("plain"), "plain");
}

TEST(DdsConversions, TimeSplitsIntoSecondsAndNanoseconds) {
  auto t = internal::toRosTime(3.25);
  EXPECT_EQ(t.sec(), 3);
  EXPECT_EQ(t.nanosec(), 250000000U);
  auto r = internal::toRosTime(0.9999999999);  // rounds up to the next second, never 1e9 ns
  EXPECT_EQ(r.sec(), 1);
  EXPECT_EQ(r.nanosec(), 0U);
  EXPECT_EQ(internal::toRosTime(-2.0).sec(), 0);
  EXPECT_NEAR(internal::fromRosTime(internal::toRosTime(12.345678)), 12.345678, 1e-9);
}

TEST(DdsConversions, PathPosesAreStampedInTheMapFrameWithYawAboutZ) {
  RobotPath path{"f1", {{0.0, 1.0, 2.0, 0.0}, {1.5, 3.0, 4.0, -2.0}}};
  auto dds = internal::toDds(path);
  EXPECT_EQ(dds.header().frame_id(), "map");
  ASSERT_EQ(dds.poses().size(), 2U);
  const auto& p = dds.poses()[1];
  EXPECT_EQ(p.header().frame_id(), "map");
  EXPECT_EQ(p.header().stamp().sec(), 1);
  EXPECT_EQ(p.header().stamp().nanosec(), 500000000U);
  EXPECT_DOUBLE_EQ(p.pose().position().x(), 3.0);
  EXPECT_DOUBLE_EQ(p.pose().position().z(), 0.0);
  EXPECT_DOUBLE_EQ(p.pose().orientation().x(), 0.0);
  EXPECT_NEAR(std::hypot(p.pose().orientation().z(), p.pose().orientation().w()), 1.0, 1e-12);
  EXPECT_NEAR(internal::yawOf(p.pose().orientation()), -2.0, 1e-12);
  EXPECT_EQ(internal::fromDds("f1", dds), path);
}

TEST(DdsConversions, RequestAndResultRoundTrip) {
  PlanRequestMsg request{"id-7",         "scene: 1",
                         "scene.yaml",   "(define (domain d))",
                         "domain.pddl",  "(define (problem p))",
                         "problem.pddl", 42,
                         12.5,           ""};
  EXPECT_EQ(internal::fromDds(internal::toDds(request)), request);
  PlanResultMsg result{
      "id-7", 30, "INVALID_ARGUMENT", "problem.pddl:3:4: bad", "", {{"f1", {{0.5, 1, 2, 0}}}}};
  EXPECT_EQ(internal::fromDds(internal::toDds(result)), result);
  PlanProgressMsg progress{"id-7", 1.5, 10, 300, "expanding"};
  EXPECT_EQ(internal::fromDds(internal::toDds(progress)), progress);
}

}  // namespace
}  // namespace asymov::ros2
