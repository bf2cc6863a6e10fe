// The validator on the B1 benchmark scene (loaded with asymov::geometry's scene loader): the facts the
// benchmark states (F1 is too tall for the beam, F2 passes; BB blocks the door) hold for the validator.
#include <gtest/gtest.h>

#include <numbers>

#include "asymov/geometry/scene_loader.h"
#include "asymov/plan/plan_builder.h"
#include "asymov/plan/plan_json.h"
#include "asymov/plan/plan_validator.h"

namespace asymov::plan {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2;

PlanFile b1Skeleton() {
  Diagnostics diagnostics;
  auto scene = geometry::loadScene(std::string(ASYMOV_PROBLEMS_DIR) + "/b1/scene.yaml", diagnostics);
  EXPECT_TRUE(scene.isOk()) << diagnostics.toString();
  if (!scene.isOk()) return {};
  PlanFile plan = planSkeleton(*scene);
  if (const auto* goal = scene->region("goal")) addGoalRegion(plan, "fb", *goal);
  plan.goals.clear();  // goals are not the point here
  return plan;
}

void addGoto(PlanFile& plan, const std::string& robot, std::vector<Waypoint> wps) {
  PlanAction a;
  a.index = static_cast<int>(plan.actions.size());
  a.pddl = "(goto " + robot + " a b ti)";
  a.kind = "goto";
  a.start = wps.front().t, a.end = wps.back().t;
  a.motions.push_back({robot, robot, {}, std::move(wps)});
  plan.actions.push_back(std::move(a));
}

ValidationReport check(PlanFile plan) {
  setFinalPoses(plan);
  ValidationOptions o;
  o.check_symbolic = false;
  return validatePlan(plan, o);
}

TEST(PlanSceneTest, B1SkeletonHasTheSceneBodies) {
  PlanFile plan = b1Skeleton();
  ASSERT_NE(plan.body("f1"), nullptr);
  ASSERT_NE(plan.body("bb"), nullptr);
  EXPECT_EQ(plan.body("bb")->kind, "object");
  EXPECT_NE(plan.grasp("f2", "bb"), nullptr);
  EXPECT_EQ(plan.grasp("f1", "bb"), nullptr);
  EXPECT_TRUE(check(plan).valid) << check(plan).toString();  // nothing starts in collision... nor moves
}

TEST(PlanSceneTest, F1IsTooTallForTheBeamAndF2PassesUnderIt) {
  PlanFile ok = b1Skeleton();
  addGoto(ok, "f1", {{0, 2, 2, 0}, {2, 2, 2, kHalfPi}, {7, 1.5, 6.0, kHalfPi}});  // forks under the beam only
  EXPECT_TRUE(check(ok).valid) << check(ok).toString();

  PlanFile tall = b1Skeleton();
  addGoto(tall, "f1", {{0, 2, 2, 0}, {2, 2, 2, kHalfPi}, {8, 1.5, 7.5, kHalfPi}});
  auto report = check(tall);
  EXPECT_FALSE(report.valid);
  EXPECT_NE(report.toString().find("f1 collides with obstacle beam"), std::string::npos) << report.toString();

  PlanFile low = b1Skeleton();
  addGoto(low, "f2", {{0, 5, 5, kHalfPi}, {2, 5, 6, kHalfPi}, {6, 1.5, 6, kHalfPi}, {8, 1.5, 7.5, kHalfPi}});
  EXPECT_TRUE(check(low).valid) << check(low).toString();
}

TEST(PlanSceneTest, BigBoxBlocksTheDoor) {
  PlanFile plan = b1Skeleton();
  addGoto(plan, "f2", {{0, 5, 5, kHalfPi}, {2, 5, 5, 0}, {10, 13, 5, 0}});
  auto report = check(plan);
  EXPECT_FALSE(report.valid);
  EXPECT_NE(report.toString().find("f2 collides with bb"), std::string::npos) << report.toString();
}

}  // namespace
}  // namespace asymov::plan
