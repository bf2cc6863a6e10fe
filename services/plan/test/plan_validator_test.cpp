// Tests of the independent plan validator: a hand-made valid plan and hand-broken copies of it.
#include "asymov/plan/plan_validator.h"

#include <gtest/gtest.h>

#include <numbers>

#include "plan_fixture.h"

namespace asymov::plan {
namespace {

using testing::makeCrossingPlan;
using testing::makeRoomPlan;

ValidationOptions options() {
  ValidationOptions o;
  o.check_symbolic = symbolicChecksAvailable();
  return o;
}

ValidationOptions geometryOnly() {
  ValidationOptions o;
  o.check_symbolic = false;
  return o;
}

std::string joined(const ValidationReport& r) { return r.toString(); }

bool mentions(const ValidationReport& r, const std::string& text) {
  for (const auto& e : r.errors)
    if (e.find(text) != std::string::npos) return true;
  return false;
}

TEST(PlanValidatorTest, AcceptsTheHandMadePlan) {
  const auto report = validatePlan(makeRoomPlan(), options());
  EXPECT_TRUE(report.valid) << joined(report);
  // 3 + 3.6 m... of motion, re-sampled at <= 2 cm.
  EXPECT_NEAR(report.path_length, 3.0 + 2.0 + 1.5 + 1.5, 1e-9);
  EXPECT_GE(report.samples_checked, static_cast<std::size_t>(report.path_length / 0.02));
  EXPECT_GT(report.pair_checks, 0u);
}

TEST(PlanValidatorTest, RejectsACollisionWithAWall) {
  PlanFile plan = makeRoomPlan();
  auto& wps = plan.actions[0].motions[0].waypoints;
  wps.insert(wps.begin() + 1, Waypoint{3, 4.0, 1.5, 0});  // forks into the wall along x = 5
  const auto report = validatePlan(plan, geometryOnly());
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "action 0 (goto r1 p_init p_take): r1 collides with obstacle wall_mid at t="))
      << joined(report);
  EXPECT_TRUE(mentions(report, "r1[forks]")) << joined(report);
}

TEST(PlanValidatorTest, RejectsACollisionWithAnotherBody) {
  PlanFile plan = makeRoomPlan();
  auto& wps = plan.actions[4].motions[0].waypoints;  // back off towards r2's parking place
  wps.back() = {wps.back().t, 6.0, 4.5, 0};
  plan.bodies[0].final_pose = {6.0, 4.5, 0};
  const auto report = validatePlan(plan, geometryOnly());
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "action 4 (goto r1 p_drop p_back): r1 collides with r2 at t="))
      << joined(report);
}

TEST(PlanValidatorTest, RejectsACarriedObjectCollidingWithAWall) {
  PlanFile plan = makeRoomPlan();
  auto& wps = plan.actions[2].motions[0].waypoints;  // carry fb through the wall along x = 5
  wps.insert(wps.begin() + 1, Waypoint{wps.front().t + 2, 4.5, 1.6, 0});
  const auto report = validatePlan(plan, geometryOnly());
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "r1-fb collides with obstacle wall_mid")) << joined(report);
  EXPECT_TRUE(mentions(report, "(fb;")) << joined(report);  // the carried box, not the robot, hits it
}

TEST(PlanValidatorTest, RejectsATeleportedObject) {
  {
    PlanFile plan = makeRoomPlan();
    plan.actions[4].motions[0].carried = {"fb"};  // fb flies along after being put down
    const auto report = validatePlan(plan, geometryOnly());
    EXPECT_FALSE(report.valid);
    EXPECT_TRUE(mentions(report, "r1 is said to carry fb but does not hold it")) << joined(report);
  }
  {
    PlanFile plan = makeRoomPlan();
    plan.bodies[2].final_pose = {4.15, 5.0, 0};  // the plan claims fb ended elsewhere
    const auto report = validatePlan(plan, geometryOnly());
    EXPECT_FALSE(report.valid);
    EXPECT_TRUE(
        mentions(report, "final: fb ends at (4.150, 4.500, 0.000) but its final pose says (4.150, 5.000"))
        << joined(report);
  }
}

TEST(PlanValidatorTest, RejectsAWrongGraspTransform) {
  PlanFile plan = makeRoomPlan();
  plan.grasps[0].object_in_robot.x = 1.35;
  const auto report = validatePlan(plan, geometryOnly());
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "action 1 (grasp r1 fb p_take b_init): fb is at (6.150, 3.000, 0.000)"))
      << joined(report);
  EXPECT_TRUE(mentions(report, "off by 0.200 m")) << joined(report);
}

TEST(PlanValidatorTest, GraspFromTheOtherEndNeedsBothEnds) {
  PlanFile plan = makeRoomPlan();
  plan.bodies[2].initial.yaw = std::numbers::pi;  // fb turned around: only the yaw + pi grasp fits
  plan.bodies[2].final_pose.yaw = std::numbers::pi;
  auto ok = validatePlan(plan, geometryOnly());
  EXPECT_TRUE(ok.valid) << joined(ok);
  plan.grasps[0].both_ends = false;
  auto bad = validatePlan(plan, geometryOnly());
  EXPECT_FALSE(bad.valid);
  EXPECT_TRUE(mentions(bad, "action 1 (grasp r1 fb p_take b_init): fb is at")) << joined(bad);
}

TEST(PlanValidatorTest, RejectsAMotionThatDoesNotStartAtTheBodysPose) {
  PlanFile plan = makeRoomPlan();
  plan.actions[2].motions[0].waypoints.front().x += 0.1;
  const auto report = validatePlan(plan, geometryOnly());
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report,
                       "action 2 (goto r1 p_take p_drop): the motion of r1 starts at (5.100, 3.000, 0.000) "
                       "but r1 is at (5.000, 3.000, 0.000) (jump of 0.100 m"))
      << joined(report);
}

TEST(PlanValidatorTest, AcceptsJumpsBelowTheTolerance) {
  PlanFile plan = makeRoomPlan();
  plan.actions[2].motions[0].waypoints.front().x += 0.0005;
  EXPECT_TRUE(validatePlan(plan, geometryOnly()).valid);
}

TEST(PlanValidatorTest, RejectsAGoalNotMet) {
  PlanFile plan = makeRoomPlan();
  plan.goals[0].xmax = 4.5;  // fb's footprint reaches x = 4.65
  const auto report = validatePlan(plan, geometryOnly());
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "goal not met: the footprint of fb [3.650, 4.650] x [4.100, 4.900]"))
      << joined(report);
  plan = makeRoomPlan();
  plan.goal_poses.push_back({"r1", {2, 3, 0}, 0.3, -1});  // r1 back near its start: it is not
  EXPECT_TRUE(mentions(validatePlan(plan, geometryOnly()), "goal not met: r1 ends at (1.500, 4.500, 0.000)"));
}

TEST(PlanValidatorTest, ForksMayOverlapOnlyTheObjectTheyHandle) {
  PlanFile plan = makeRoomPlan();
  // The crate stands where r1's forks (not its body) end up after an extra goto.
  plan.bodies[3].initial = plan.bodies[3].final_pose = {2.6, 1.2, 0};
  PlanAction extra = plan.actions[4];
  extra.index = 5;
  extra.pddl = "(goto r1 p_back p_crate)";
  const double t = extra.end;
  extra.start = t, extra.end = t + 4;
  extra.motions[0].waypoints = {{t, 1.5, 4.5, 0}, {t + 4, 1.5, 1.2, 0}};
  plan.actions.push_back(extra);
  plan.bodies[0].final_pose = {1.5, 1.2, 0};
  plan.ipc_plan += extra.pddl + "\n";
  const auto report = validatePlan(plan, options());
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "action 5 (goto r1 p_back p_crate): r1 collides with crate"))
      << joined(report);
  EXPECT_TRUE(mentions(report, "r1[forks] vs crate")) << joined(report);
  EXPECT_EQ(report.errors.size(), 1u) << joined(report);  // the fb overlaps before/after grasping are fine
}

TEST(PlanValidatorTest, ForkOverlapWithoutAGraspIsACollision) {
  PlanFile plan = makeRoomPlan();
  plan.actions.resize(1);  // drive the forks under fb, but never grasp it
  plan.ipc_plan.clear();
  plan.bodies[0].final_pose = {5, 3, 0};
  plan.bodies[2].final_pose = plan.bodies[2].initial;
  plan.goals.clear();
  const auto report = validatePlan(plan, geometryOnly());
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "r1[forks] vs fb")) << joined(report);
}

TEST(PlanValidatorTest, RejectsLeavingTheWorkspaceAndBadTimes) {
  PlanFile plan = makeCrossingPlan(false);
  plan.actions[0].motions[0].waypoints.back().x = 9.0;  // forks reach x = 10.6 > 10
  plan.bodies[0].final_pose.x = 9.0;
  auto report = validatePlan(plan, geometryOnly());
  EXPECT_TRUE(mentions(report, "r1 collides with the workspace bounds")) << joined(report);
  plan = makeCrossingPlan(false);
  plan.actions[1].motions[0].waypoints.back().t = plan.actions[1].motions[0].waypoints.front().t;
  report = validatePlan(plan, geometryOnly());
  EXPECT_TRUE(mentions(report, "waypoint times of r2 do not increase at waypoint 1")) << joined(report);
}

TEST(PlanValidatorTest, ConcurrentRobotsAreCheckedAtCommonTimes) {
  const auto sequential = validatePlan(makeCrossingPlan(false), geometryOnly());
  EXPECT_TRUE(sequential.valid) << joined(sequential);
  const auto concurrent = validatePlan(makeCrossingPlan(true), geometryOnly());
  EXPECT_FALSE(concurrent.valid);
  EXPECT_TRUE(mentions(concurrent, "action 0 (goto r1 a b): r1 collides with r2 at t="))
      << joined(concurrent);
  EXPECT_TRUE(mentions(concurrent, "action 1 (goto r2 c d): r2 collides with r1 at t="))
      << joined(concurrent);
}

TEST(PlanValidatorTest, AnotherRobotsSampleTimesCheckOnlyWhatMovesThen) {
  // The same motion gets the same verdict against a body at rest whether or not another robot
  // moves meanwhile: r1's corner pass is checked at r1's own samples (where it is clear), not also
  // at r2's (half-way between r1's, where the corner cuts the crate by 1.4 mm).
  const auto sequential = validatePlan(testing::makeCornerPassPlan(false), geometryOnly());
  EXPECT_TRUE(sequential.valid) << joined(sequential);
  const auto concurrent = validatePlan(testing::makeCornerPassPlan(true), geometryOnly());
  EXPECT_TRUE(concurrent.valid) << joined(concurrent);
  // Bodies that move at those times are still checked there (ConcurrentRobotsAreCheckedAtCommonTimes).
  EXPECT_GT(concurrent.samples_checked, sequential.samples_checked);
}

TEST(PlanValidatorTest, ARobotCannotDoTwoThingsAtOnce) {
  PlanFile plan = makeCrossingPlan(false);
  plan.actions[1].motions[0].robot = "r1";  // r1 starts a second goto while still driving the first
  plan.actions[1].motions[0].waypoints.front() = {6, 8, 3.5, 0};
  plan.actions[1].motions[0].waypoints.back() = {10, 8, 5, 0};
  plan.actions[1].start = 5;
  plan.actions[1].motions[0].waypoints.front().t = 5;
  auto report = validatePlan(plan, geometryOnly());
  EXPECT_TRUE(mentions(report, "r1 starts at t=5.000 before its previous action 0 ends at t=6.000"))
      << joined(report);
}

TEST(PlanValidatorTest, ConditionalObstacleFollowsItsFact) {
  if (!symbolicChecksAvailable()) GTEST_SKIP() << "built without asymov::symbolic";
  const auto open_first = validatePlan(makeRoomPlan(true), options());
  EXPECT_TRUE(open_first.valid) << joined(open_first);
  // The door is opened after r1 already drove through it.
  PlanFile late = makeRoomPlan(true);
  std::swap(late.actions[0], late.actions[1]);
  late.actions[0].index = 0, late.actions[1].index = 1;
  std::swap(late.actions[0].start, late.actions[1].start);
  late.actions[1].start = late.actions[0].end;
  late.actions[1].end = late.actions[1].start;
  for (auto& w : late.actions[0].motions[0].waypoints) w.t -= 1;
  late.actions[0].start -= 1, late.actions[0].end -= 1;
  late.ipc_plan.clear();
  auto report = validatePlan(late, options());
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "collides with obstacle door")) << joined(report);
}

TEST(PlanValidatorTest, SymbolicErrorsAreReported) {
  if (!symbolicChecksAvailable()) GTEST_SKIP() << "built without asymov::symbolic";
  PlanFile plan = makeRoomPlan();
  plan.actions[3].pddl = "(ungrasp r1 fb p_drop b_init)";  // (reach p_drop b_init) is false
  plan.ipc_plan.clear();
  auto report = validatePlan(plan, options());
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "symbolic: ")) << joined(report);
  plan = makeRoomPlan();
  plan.problem_file = testing::dataPath("missing.pddl");
  EXPECT_TRUE(mentions(validatePlan(plan, options()), "symbolic: ")) << "missing problem file";
}

TEST(PlanValidatorTest, IpcPlanMustMatchTheActions) {
  PlanFile plan = makeRoomPlan();
  plan.ipc_plan = "; the plan\n(GOTO r1 p_init   p_take)\n(grasp r1 fb p_take b_init)\n";
  auto report = validatePlan(plan, geometryOnly());
  EXPECT_TRUE(mentions(report, "ipc_plan has 2 steps but the plan has 5 actions")) << joined(report);
}

TEST(PlanValidatorTest, UnreadableShapeFilesAreReported) {
  PlanFile plan = makeCrossingPlan(false);
  geometry::Shape mesh;
  mesh.kind = geometry::Shape::Kind::kOcTree;
  mesh.file = "/nonexistent/map.bt";
  plan.obstacles.push_back({"map", {mesh}, ""});
  auto report = validatePlan(plan, geometryOnly());
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "obstacle map shape 0: /nonexistent/map.bt: cannot open OctoMap file"))
      << joined(report);
}

}  // namespace
}  // namespace asymov::plan

namespace asymov::plan {
namespace {

// Bad plans built in memory (not through the reader) give errors, never a crash or a hang.
TEST(PlanValidatorTest, MalformedPlansGiveErrorsNotCrashes) {
  ValidationOptions o;
  o.check_symbolic = false;
  PlanFile plan = testing::makeRoomPlan();
  plan.actions[0].motions[0].robot = "ghost";
  plan.actions[1].object = "r2";
  plan.actions[2].motions[0].waypoints.clear();
  plan.actions[3].kind = "fly";
  plan.actions[4].motions[0].waypoints.back().x = 1e12;
  plan.bodies[3].shapes.clear();
  plan.grasps.push_back({"fb", "r1", {}, false, {}});
  const auto report = validatePlan(plan, o);
  EXPECT_FALSE(report.valid);
  const std::string all = report.toString();
  EXPECT_NE(all.find("moving robot 'ghost' is not a robot of the plan"), std::string::npos) << all;
  EXPECT_NE(all.find("'r2' is not an object of the plan"), std::string::npos) << all;
  EXPECT_NE(all.find("the motion of r1 has no waypoints"), std::string::npos) << all;
  EXPECT_NE(all.find("unknown kind 'fly'"), std::string::npos) << all;
  EXPECT_NE(all.find("is outside the workspace"), std::string::npos) << all;
  EXPECT_NE(all.find("body crate: has no collision shapes"), std::string::npos) << all;
  EXPECT_NE(all.find("grasp fb/r1: fb is not a robot"), std::string::npos) << all;
  PlanFile empty;
  EXPECT_TRUE(validatePlan(empty, o).valid);  // nothing to do is trivially valid
  EXPECT_FALSE(
      validatePlan(empty, ValidationOptions{}).valid);  // but the symbolic check needs the PDDL files
}

}  // namespace
}  // namespace asymov::plan

namespace asymov::plan {
namespace {

// Issue 17: a robot whose body box is offset from its reference point, so that the point is outside
// the workspace while every shape is inside, made the validator refuse the planner's own plan
// (exit 50). The rule (docs/plan-format.md) is the shapes' footprint.
PlanFile offsetBodyPlan(double reference_x) {
  PlanFile plan;
  plan.xmin = 0, plan.xmax = 10, plan.ymin = 0, plan.ymax = 10;
  geometry::Shape box;
  box.kind = geometry::Shape::Kind::kBox;
  box.size_x = box.size_y = box.size_z = 1.0;
  box.offset = {2.0, 0, 0.5, 0};  // the box is 2 m in front of the reference point
  const geometry::Pose2 start{reference_x, 5, 0}, goal{reference_x, 6, 0};
  plan.bodies.push_back({"r", "robot", {box}, start, goal});
  PlanAction a;
  a.pddl = "(goto r p1 p2)";
  a.kind = "goto";
  a.start = 0, a.end = 1;
  a.motions.push_back({"r", "r", {}, {{0, start.x, start.y, 0}, {1, goal.x, goal.y, 0}}});
  plan.actions.push_back(a);
  return plan;
}

TEST(PlanValidatorTest, BodyOffsetFromItsReferencePointIsJudgedByItsShapes) {
  ValidationOptions o;
  o.check_symbolic = false;
  // Reference point at x = -1.4: outside, but the box spans x in [0.1, 1.1].
  auto report = validatePlan(offsetBodyPlan(-1.4), o);
  EXPECT_TRUE(report.valid) << report.toString();
  // At x = -2.3 the box spans [-0.8, 0.2]: partly outside the workspace.
  report = validatePlan(offsetBodyPlan(-2.3), o);
  EXPECT_FALSE(report.valid);
  EXPECT_NE(report.toString().find("the workspace bounds"), std::string::npos) << report.toString();
  // Far beyond the body's reach: refused at once, not sampled every 2 cm.
  report = validatePlan(offsetBodyPlan(-1e8), o);
  EXPECT_FALSE(report.valid);
  EXPECT_NE(report.toString().find("is outside the workspace (its shapes cannot be inside)"),
            std::string::npos)
      << report.toString();
}

}  // namespace
}  // namespace asymov::plan
