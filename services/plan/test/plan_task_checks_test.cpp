// The validator's checks against the ground task and the resting world, on the hand-made room plan:
// causal order of the action intervals, the places of a symbolic action, bodies at rest.
#include <gtest/gtest.h>

#include "asymov/plan/plan_validator.h"
#include "plan_fixture.h"

namespace asymov::plan {
namespace {

using testing::findAction;
using testing::makeRoomPlan;

bool mentions(const ValidationReport& r, const std::string& text) {
  return r.toString().find(text) != std::string::npos;
}

TEST(PlanTaskChecksTest, AnActionMayNotStartBeforeItsAchieverEnds) {
  if (!symbolicChecksAvailable()) GTEST_SKIP() << "built without asymov::symbolic";
  PlanFile plan = makeRoomPlan(true);
  ASSERT_TRUE(validatePlan(plan).valid) << validatePlan(plan).toString();
  auto& grasp = plan.actions[static_cast<std::size_t>(findAction(plan, "(grasp r1 fb p_take b_init)"))];
  grasp.start -= 0.5;  // while r1 is still driving to p_take
  const auto report = validatePlan(plan);
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report,
                       "before action 1 (goto r1 p_init p_take) ends at t=7.000, which makes its "
                       "precondition (at r1 p_take) true"))
      << report.toString();
}

TEST(PlanTaskChecksTest, NoActionOverlapsOneThatFalsifiesItsPrecondition) {
  if (!symbolicChecksAvailable()) GTEST_SKIP() << "built without asymov::symbolic";
  PlanFile plan = makeRoomPlan(true);
  // r1 leaves p_init (the goto deletes (at r1 p_init)) while the door opening needs it there.
  plan.actions[0].start = 0, plan.actions[0].end = 1.5;
  const auto report = validatePlan(plan);
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report,
                       "action 0 (open-door r1 d1 p_init) [t=0.000, 1.500] overlaps action 1 (goto r1 "
                       "p_init p_take) [t=1.000, 7.000], which makes its precondition (at r1 p_init) "
                       "false"))
      << report.toString();
}

TEST(PlanTaskChecksTest, SymbolicActionHappensAtRestInsideItsPlace) {
  PlanFile plan = makeRoomPlan(true);
  plan.actions[0].robot = "r1";
  plan.actions[0].places.push_back({"p_init", "switch_area", 1.5, 2.5, 2.5, 3.5});
  ValidationOptions geometry_only;
  geometry_only.check_symbolic = false;
  EXPECT_TRUE(validatePlan(plan, geometry_only).valid) << validatePlan(plan, geometry_only).toString();
  plan.actions[0].places[0].xmin = 4.0, plan.actions[0].places[0].xmax = 4.5;
  auto report = validatePlan(plan, geometry_only);
  EXPECT_TRUE(mentions(report,
                       "action 0 (open-door r1 d1 p_init): r1 is at (2.000, 3.000, 0.000) at t=0.000, "
                       "2.000 m outside region switch_area [4.000, 4.500] x [2.500, 3.500] of its place "
                       "p_init"))
      << report.toString();
  // The room problem has no specific positions: the place names none of them.
  if (symbolicChecksAvailable()) {
    EXPECT_TRUE(
        mentions(validatePlan(plan), "place p_init / switch_area is no specific position in a region"))
        << validatePlan(plan).toString();
  }
  // Driving off before the door is open.
  plan = makeRoomPlan(true);
  plan.actions[0].robot = "r1";
  plan.actions[0].end = 2;
  report = validatePlan(plan, geometry_only);
  EXPECT_TRUE(mentions(report, "r1 starts at t=1.000 before its previous action 0 ends at t=2.000"))
      << report.toString();
}

TEST(PlanTaskChecksTest, BodiesAtRestAreCheckedToo) {
  PlanFile plan = makeRoomPlan();
  ValidationOptions geometry_only;
  geometry_only.check_symbolic = false;
  plan.bodies[3].initial = plan.bodies[3].final_pose = {5.0, 1.0, 0};  // the crate inside wall_mid
  auto report = validatePlan(plan, geometry_only);
  EXPECT_TRUE(mentions(report, "at rest: crate collides with obstacle wall_mid at t=0.00"))
      << report.toString();
  plan = makeRoomPlan();
  plan.bodies[3].initial = plan.bodies[3].final_pose = {8.5, 4.6, 0};  // under parked r2
  report = validatePlan(plan, geometry_only);
  EXPECT_TRUE(mentions(report, "at rest: r2 collides with crate at t=0.00")) << report.toString();
  plan = makeRoomPlan();
  plan.bodies[3].initial = plan.bodies[3].final_pose = {9.9, 1.5, 0};  // half out of the room
  report = validatePlan(plan, geometry_only);
  EXPECT_TRUE(mentions(report, "at rest: crate collides with the workspace bounds")) << report.toString();
}

}  // namespace
}  // namespace asymov::plan
