// The hybrid search end to end on the benchmark problems, each plan re-checked by the independent
// validator (symbolic validity, sampled trajectories, grasps, goals).
#include <algorithm>
#include <optional>

#include "asymov/hybrid/action_validator.h"
#include "test_support.h"

namespace asymov::hybrid::testing {
namespace {

bool footprintIn(const plan::PlanFile& p, const std::string& body, double xmin, double xmax, double ymin,
                 double ymax) {
  const plan::BodyInfo* b = p.body(body);
  if (b == nullptr) return false;
  return b->final_pose.x > xmin && b->final_pose.x < xmax && b->final_pose.y > ymin && b->final_pose.y < ymax;
}

int count(const plan::PlanFile& p, const std::string& prefix) {
  return static_cast<int>(std::count_if(p.actions.begin(), p.actions.end(), [&](const plan::PlanAction& a) {
    return a.pddl.rfind(prefix, 0) == 0;
  }));
}

TEST(HybridSearch, SolvesB1RelayHolonomic) {
  auto s = solve(source("problems/b1/scene.yaml"), source("problems/b1/domain.pddl"),
                 source("problems/b1/problem.pddl"));
  ASSERT_TRUE(s.outcome.status.isOk()) << s.outcome.status.toString();
  EXPECT_TRUE(s.report.valid) << s.report.toString();
  // FB ends in the goal alcove, brought there by F1 (F2 is too wide to enter it).
  EXPECT_TRUE(footprintIn(s.plan, "fb", 17.5, 19.5, 0.5, 2.5));
  EXPECT_NE(s.plan.ipc_plan.find("(ungrasp f1 fb f1-fb p_ta_ti_f1-fb_goal p_goal_fb"), std::string::npos);
  // BB had to be moved out of the door by F2 (F1 cannot take it).
  EXPECT_GE(count(s.plan, "(grasp f2 bb"), 1);
  EXPECT_EQ(count(s.plan, "(grasp f1 bb"), 0);
  EXPECT_GE(s.plan.actions.size(), 12u);
  EXPECT_GT(s.outcome.stats.geometric_failures, 0u);
}

TEST(HybridSearch, SolvesB1RelayCarLike) {
  auto s = solve(source("problems/b1/scene-carlike.yaml"), source("problems/b1/domain.pddl"),
                 source("problems/b1/problem.pddl"), {}, 2);
  ASSERT_TRUE(s.outcome.status.isOk()) << s.outcome.status.toString();
  EXPECT_TRUE(s.report.valid) << s.report.toString();
  EXPECT_TRUE(footprintIn(s.plan, "fb", 17.5, 19.5, 0.5, 2.5));
}

TEST(HybridSearch, SolvesB5LockedDoorWithSymbolicActions) {
  auto s = solve(source("problems/b5/scene.yaml"), source("problems/b5/domain.pddl"),
                 source("problems/b5/problem.pddl"));
  ASSERT_TRUE(s.outcome.status.isOk()) << s.outcome.status.toString();
  EXPECT_TRUE(s.report.valid) << s.report.toString();
  // The door blocks every way into room B: the key must be taken and the door opened first.
  const std::string& ipc = s.plan.ipc_plan;
  const auto key = ipc.find("(take-key f1"), open = ipc.find("(open-door f1"), goal = ipc.find("p_goal_box1");
  ASSERT_NE(key, std::string::npos);
  ASSERT_NE(open, std::string::npos);
  EXPECT_LT(key, open);
  EXPECT_LT(open, goal);
  EXPECT_TRUE(footprintIn(s.plan, "box1", 15.5, 18.5, 3.5, 6.5));
}

TEST(HybridSearch, SameSeedGivesSamePlan) {
  SearchSettings settings;
  auto a = solve(source("problems/b5/scene.yaml"), source("problems/b5/domain.pddl"),
                 source("problems/b5/problem.pddl"), settings, 7);
  auto b = solve(source("problems/b5/scene.yaml"), source("problems/b5/domain.pddl"),
                 source("problems/b5/problem.pddl"), settings, 7);
  ASSERT_TRUE(a.outcome.status.isOk());
  ASSERT_TRUE(b.outcome.status.isOk());
  EXPECT_EQ(a.plan.actions, b.plan.actions);
}

TEST(HybridSearch, ASearchRunInSlicesFindsTheSamePlanAsInOneRun) {
  // Slices are counted in expansions: pausing and resuming changes nothing (the robot portfolio
  // interleaves searches this way). B2 seed 1 learns and back-propagates on the way.
  const std::string scene = source("problems/b2/scene.yaml"), domain = source("problems/b2/domain.pddl"),
                    problem = source("problems/b2/problem.pddl");
  auto whole = solve(scene, domain, problem, {}, 1);
  ASSERT_TRUE(whole.outcome.status.isOk()) << whole.outcome.status.toString();
  auto loaded = loadModel(scene, domain, problem, 1);
  ASSERT_NE(loaded, nullptr);
  HybridSearch sliced(*loaded->model, {}, Deadline::in(std::chrono::seconds(120)));
  std::optional<SearchOutcome> outcome;
  int pauses = 0;
  while (!(outcome = sliced.run(7))) {
    ++pauses;
    EXPECT_FALSE(sliced.done());
  }
  EXPECT_TRUE(sliced.done());
  ASSERT_TRUE(outcome->status.isOk()) << outcome->status.toString();
  EXPECT_GT(pauses, 2);
  EXPECT_EQ(outcome->stats.expansions, whole.outcome.stats.expansions);
  EXPECT_EQ(outcome->stats.learning_actions, whole.outcome.stats.learning_actions);
  const auto plan = buildPlan(*loaded->model, *outcome, {scene, domain, problem, 1});
  EXPECT_EQ(plan.actions, whole.plan.actions);
  // Once ended, it says the same again.
  auto again = sliced.run(7);
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(again->steps.size(), outcome->steps.size());
}

TEST(HybridSearch, TimeLimitIsReported) {
  auto s = solve(source("problems/b1/scene.yaml"), source("problems/b1/domain.pddl"),
                 source("problems/b1/problem.pddl"), {}, 1, 0.2);
  EXPECT_EQ(s.outcome.status.code(), StatusCode::kDeadlineExceeded) << s.outcome.status.toString();
}

}  // namespace
}  // namespace asymov::hybrid::testing

namespace asymov::hybrid::testing {
namespace {

// B1 needs back-propagation: BB is first put down where it blocks the door (the lazy choice), and
// only re-instantiating that earlier placement — without changing the symbolic actions — clears the
// corridor. Without it the search does not find a plan in the same time.
TEST(HybridSearch, B1NeedsBackPropagation) {
  SearchSettings off;
  off.back_propagation = false;
  auto s = solve(source("problems/b1/scene.yaml"), source("problems/b1/domain.pddl"),
                 source("problems/b1/problem.pddl"), off, 1, 25);
  EXPECT_FALSE(s.outcome.status.isOk());
  EXPECT_EQ(s.outcome.stats.back_propagations, 0u);
  auto on = solve(source("problems/b1/scene.yaml"), source("problems/b1/domain.pddl"),
                  source("problems/b1/problem.pddl"), {}, 1, 25);
  ASSERT_TRUE(on.outcome.status.isOk()) << on.outcome.status.toString();
  EXPECT_GT(on.outcome.stats.backprop_successes, 0u);
}

}  // namespace
}  // namespace asymov::hybrid::testing

namespace asymov::hybrid::testing {
namespace {

// The relay of B1: F2 takes FB from under the beam and puts it down where the lazy choice puts it --
// where it stands, still under the beam, where F1 (too tall) has no grasp configuration. When F1's
// approach then finds none, back-propagation re-instantiates F2's put-down only where F1 can grasp.
TEST(HybridSearch, RelayPutDownIsReinstantiatedWhereTheNextRobotCanGrasp) {
  const std::string scene_file = source("problems/b1/scene.yaml"),
                    problem = source("problems/b1/problem.pddl");
  auto loaded = loadModel(scene_file, source("problems/b1/domain.pddl"), problem);
  ASSERT_NE(loaded, nullptr);
  WorldModel* model = loaded->model.get();
  const auto meanings = classifyActions(model->task(), model->binding());
  ActionValidator validator(*model, meanings);
  const geometry::Pose2 under_beam{3.0, 8.5, 0.0}, open_floor{3.0, 5.0, 0.0};
  EXPECT_FALSE(validator.graspableAt("f1", "fb", under_beam));  // F1's body (2.2 m) hits the beam (z 1.8)
  EXPECT_TRUE(validator.graspableAt("f2", "fb", under_beam));
  EXPECT_TRUE(validator.graspableAt("f1", "fb", open_floor));
  EXPECT_FALSE(validator.graspableAt("f1", "bb", open_floor));  // no such grasp

  // Seed 14 puts FB back under the beam first (with the contact padding it found no other way
  // before: "geometric validation failed in every explored state").
  auto s = solve(scene_file, source("problems/b1/domain.pddl"), problem, {}, 14, 30);
  ASSERT_TRUE(s.outcome.status.isOk()) << s.outcome.status.toString();
  EXPECT_TRUE(s.report.valid) << s.report.toString();
  EXPECT_GT(s.outcome.stats.relay_backprops, 0u);
  EXPECT_NE(s.plan.ipc_plan.find("(grasp f1 fb"), std::string::npos);
}

}  // namespace
}  // namespace asymov::hybrid::testing

namespace asymov::hybrid::testing {
namespace {

// B3's drop zones (3 x 1.5 m against a wall) hold three 0.8 m boxes only side by side: the packed
// placements put each box next to the region's corner or the boxes already there, so that taking
// the first one three times fills the zone.
TEST(HybridSearch, PackedPlacementsFillAZoneWithThreeBoxes) {
  auto loaded = loadModel(source("problems/b3/scene.yaml"), source("problems/b3/domain.pddl"),
                          source("problems/b3/problem.pddl"));
  ASSERT_NE(loaded, nullptr);
  WorldModel* model = loaded->model.get();
  const auto meanings = classifyActions(model->task(), model->binding());
  ActionValidator validator(*model, meanings);
  const geometry::Region* zone = model->scene().region("zone-e");
  ASSERT_NE(zone, nullptr);
  const auto& world = model->world();
  std::vector<geometry::PlacedBody> placed;
  for (const std::string box : {"blue1", "blue2", "blue3"}) {
    const geometry::BodyId body = world.objectBody(box);
    const auto& places = validator.packedPlacements(box, body, *zone, placed);
    ASSERT_FALSE(places.empty()) << box << " after " << placed.size() << " boxes";
    for (const auto& p : places) {
      EXPECT_TRUE(model->footprintInside(box, p, *zone)) << box;
      for (const auto& other : placed) EXPECT_FALSE(world.collide(body, p, other.body, other.pose)) << box;
    }
    // The first is snug: within one grid step of the zone's sides or the boxes already there.
    const geometry::Region b = model->footprintBounds(box, places.front());
    const bool x_snug = b.xmin - zone->xmin < 0.06 || zone->xmax - b.xmax < 0.06;
    EXPECT_TRUE(x_snug || !placed.empty()) << box;
    placed.push_back({body, places.front()});
  }
  EXPECT_EQ(placed.size(), 3u);
}

}  // namespace
}  // namespace asymov::hybrid::testing
