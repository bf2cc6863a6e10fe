// The TAMP benchmark suite solved end to end for one fixed seed (issue 6; B2 seed 9 and B3 seed 2 are
// solved in 1-5 s; 17 in 20 B2 seeds and 20 in 20 B3 seeds are solved within 20 s): B2 (wall of movable
// crates), B3 (sorting with distractors, two robots), B4 (non-monotonic bays),
// B7 (B1 with the environment as an OctoMap, the plan also valid against the exact primitives) and a
// generated B6 warehouse of size (2 robots, 4 boxes, 2 rooms). Each plan must pass the independent
// validator (symbolic validity, sampled collisions, goals) and have a plausible number of actions.
// Regression: B4 failed with exit 11 (elements of a grasp approach occupied by another box were
// reported as "no candidates", so back-propagation never moved the box out of the bay); B6 seed 1 of
// (4, 12, 4) gave a plan whose approach slid forks under a box no grasp followed (exit 50).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "asymov/hybrid/planning_pipeline.h"
#include "asymov/plan/plan_builder.h"
#include "bench_families.h"
#include "bench_gen.h"
#include "test_support.h"

namespace asymov::hybrid {
namespace {

using testing::solve;
using testing::source;

void expectSolved(const testing::Solved& s, std::size_t min_actions, std::size_t max_actions) {
  ASSERT_TRUE(s.outcome.status.isOk()) << s.outcome.status.toString();
  EXPECT_TRUE(s.report.valid) << s.report.toString();
  EXPECT_GE(s.plan.actions.size(), min_actions);
  EXPECT_LE(s.plan.actions.size(), max_actions);
}

TEST(BenchmarkProblems, B2WallOfCratesOpenedAndPayloadsThrough) {
  // Every gap of the wall is narrower than F1: at least one crate of each of the three columns must
  // be taken out (crate cCR: column C, row R), then both payloads carried through, then F1 home.
  const auto s = solve(source("problems/b2/scene.yaml"), source("problems/b2/domain.pddl"),
                       source("problems/b2/problem.pddl"), {}, 5, 60);
  expectSolved(s, 3 * 4 + 2 * 4 + 1, 80);
  std::set<char> columns;
  for (const auto& a : s.plan.actions) {
    if (a.kind == "grasp" && a.object.size() == 3 && a.object[0] == 'c') columns.insert(a.object[1]);
  }
  EXPECT_EQ(columns, (std::set<char>{'1', '2', '3'}));
  // From an approach that slid the forks under a crate, only its grasp is generated (driving
  // elsewhere was two thirds of the failed validations on seed 5, unsolved in 20 s then).
  EXPECT_GT(s.outcome.stats.pruned_forks_under, 0u);
}

TEST(BenchmarkProblems, B3SortingWithDistractorsSolvedAndValid) {
  // Three blue boxes into zone E, three green into zone W (packed: three boxes fill a zone only side
  // by side), red distractors anywhere; the validator checks every footprint against its zone.
  // Seed 2, a regression: its raw search outcome had f1's body edge exactly on f2's (x = 2.45) in
  // action 32 -- free for the planner's check, a contact for the independent validator; the
  // planner's bodies now carry a 1 mm contact padding (CollisionWorld::kContactPadding).
  const auto s = solve(source("problems/b3/scene.yaml"), source("problems/b3/domain.pddl"),
                       source("problems/b3/problem.pddl"), {}, 2, 90);
  expectSolved(s, 6 * 3, 160);
  int delivered = 0;
  for (const auto& a : s.plan.actions) {
    if (a.kind == "ungrasp" &&
        (a.pddl.find("p_zone-e_") != std::string::npos || a.pddl.find("p_zone-w_") != std::string::npos))
      ++delivered;
  }
  EXPECT_GE(delivered, 6);
}

TEST(BenchmarkProblems, B3DistractorsArePutDownOutsideTheDeliveryZones) {
  // Seed 13: a red box moved out of the way was put down in zone E's corner, the blues packed
  // against it left no room for the third (unsolved in 20 s). Put-downs "anywhere" now stay out of
  // the regions other objects are delivered into (soft: anywhere when nothing else is left).
  const auto s = solve(source("problems/b3/scene.yaml"), source("problems/b3/domain.pddl"),
                       source("problems/b3/problem.pddl"), {}, 13, 60);
  expectSolved(s, 6 * 3, 160);
  int reds = 0;
  for (const auto& b : s.plan.bodies) {
    if (b.kind != "object" || b.name.rfind("red", 0) != 0) continue;
    ++reds;
    const double half = 0.4 * (std::abs(std::cos(b.final_pose.yaw)) + std::abs(std::sin(b.final_pose.yaw)));
    for (const auto& [x0, x1] :
         {std::pair{12.5, 14.0}, std::pair{0.0, 1.5}}) {  // zone E, zone W (y 5.5..8.5)
      const bool inside = b.final_pose.x + half > x0 && b.final_pose.x - half < x1 &&
                          b.final_pose.y + half > 5.5 && b.final_pose.y - half < 8.5;
      EXPECT_FALSE(inside) << b.name << " at (" << b.final_pose.x << ", " << b.final_pose.y << ")";
    }
  }
  EXPECT_EQ(reds, 6);
}

TEST(BenchmarkProblems, B4NonMonotonicBaysSolvedAndValid) {
  // Four boxes must leave two dead-end bays and come back swapped: at least 4 x (goto, grasp, goto,
  // ungrasp) for the greens plus moving red and blue out and back.
  const auto s = solve(source("problems/b4/scene.yaml"), source("problems/b4/domain.pddl"),
                       source("problems/b4/problem.pddl"), {}, 1, 60);
  expectSolved(s, 24, 80);
  EXPECT_GT(s.outcome.stats.back_propagations, 0u);
}

TEST(BenchmarkProblems, B8BatteriesAreRechargedOrSpentAndTheTeamStillMovesAtOnce) {
  // B1's scene and relay with numeric fluents: a motion costs one unit of the driver's battery
  // (2 of 4 at the start); B1's plan has F2 drive four times. The plan passes the validator, which
  // replays the batteries (no motion below 1 unit), and the pipeline's team schedule still lets F1
  // and F2 move at once: it orders only the actions that use one battery.
  PlanningRequest request;
  request.scene_file = source("problems/b1/scene.yaml");
  request.domain_file = source("problems/b8/domain.pddl");
  request.problem_file = source("problems/b8/problem.pddl");
  request.world.seed = 1;
  const PlanningResult r = runPlanningPipeline(request);
  ASSERT_TRUE(r.plan.has_value()) << r.status.toString();
  const auto report = plan::validatePlan(*r.plan);
  EXPECT_TRUE(report.valid) << report.toString();
  std::map<std::string, int> motions;
  int recharges = 0;
  for (const auto& a : r.plan->actions) {
    if (a.pddl.rfind("(recharge ", 0) == 0) ++recharges;
    if (a.kind == "goto") ++motions[a.pddl.substr(a.pddl.rfind(' ') + 1)];  // the battery: last argument
  }
  EXPECT_GE(r.plan->actions.size(), 12u);
  // Without a recharge a battery drives at most twice.
  for (const auto& [battery, n] : motions) EXPECT_LE(n, 2 + 4 * recharges) << battery;
  EXPECT_EQ(r.schedule_warning, "");
  EXPECT_LT(r.plan->makespan(), 0.95 * r.sequential_duration);
}

TEST(BenchmarkProblems, B7OctoMapSolvedAndValidAgainstThePrimitives) {
  const auto s = solve(source("problems/b7/scene.yaml"), source("problems/b7/domain.pddl"),
                       source("problems/b7/problem.pddl"), {}, 1, 60);
  expectSolved(s, 10, 20);  // the relay: 12 actions in the paper
  // The same plan against B1's exact walls, beam and alcove: a plan of B1's scene then (the validator
  // compares the plan's world with the scene it names).
  Diagnostics d;
  auto exact = geometry::loadScene(source("problems/b1/scene.yaml"), d);
  ASSERT_TRUE(exact.isOk()) << d.toString();
  plan::PlanFile against = s.plan;
  against.obstacles = plan::planSkeleton(*exact).obstacles;
  against.scene_file = exact->file;
  const auto report = plan::validatePlan(against);
  EXPECT_TRUE(report.valid) << report.toString();
}

// A generated B6 warehouse in a scratch folder, removed with the object; planned with the seed it
// was generated with (as `asymov bench` does).
struct Warehouse {
  Warehouse(int robots, int boxes, int rooms, std::uint64_t seed = 1)
      : seed(seed),
        dir(std::filesystem::temp_directory_path() /
            ("asymov-b6-" + std::to_string(robots) + "-" + std::to_string(boxes) + "-" +
             std::to_string(rooms) + "-s" + std::to_string(seed) + "-test")) {
    coordinator::WarehouseSpec spec;
    spec.robots = robots;
    spec.boxes = boxes;
    spec.rooms = rooms;
    spec.seed = seed;
    ok = coordinator::writeWarehouse(spec, dir.string()).isOk();
  }
  ~Warehouse() { std::filesystem::remove_all(dir); }
  testing::Solved solve(SearchSettings settings = {}) const {
    return testing::solve((dir / "scene.yaml").string(), (dir / "domain.pddl").string(),
                          (dir / "problem.pddl").string(), settings, seed, 60);
  }
  std::uint64_t seed;
  std::filesystem::path dir;
  bool ok = false;
};

TEST(BenchmarkProblems, B6WarehouseTwoRobotsFourBoxesTwoRooms) {
  const Warehouse w(2, 4, 2);
  ASSERT_TRUE(w.ok);
  expectSolved(w.solve(), 4 * 3, 60);  // each box: at least goto, grasp, (goto carrying,) ungrasp
}

TEST(BenchmarkProblems, B6TwoRobotsEightBoxesDefersSuccessorsThatAreNotHelpful) {
  // Four rooms, eight boxes: states have more successors than kHelpfulBranching, so those not
  // through FF's helpful actions wait in the frontier; the plan is the same kind either way, the
  // ablation evaluates every successor at once.
  const Warehouse w(2, 8, 4);
  ASSERT_TRUE(w.ok);
  const auto with = w.solve();
  expectSolved(with, 8 * 3, 120);
  EXPECT_GT(with.outcome.stats.deferred, 0u);
  SearchSettings off;
  off.helpful_actions = false;
  const auto without = w.solve(off);
  expectSolved(without, 8 * 3, 120);
  EXPECT_EQ(without.outcome.stats.deferred, 0u);
  EXPECT_LT(with.outcome.stats.evaluations, without.outcome.stats.evaluations);
}

// A generated instance written to a folder of the temporary directory (empty path, with a test
// failure, when it cannot be).
std::filesystem::path generateInto(const coordinator::FamilySpec& spec, const std::string& name) {
  const auto instance = coordinator::generateFamily(spec);
  EXPECT_TRUE(instance.isOk()) << instance.status().toString();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / name;
  if (!instance.isOk() || !coordinator::writeInstance(*instance, dir.string()).isOk()) {
    ADD_FAILURE() << "cannot write " << dir;
    return {};
  }
  return dir;
}

TEST(BenchmarkProblems, RelayHandOverBehindADoorOnlyTheFirstRobotPasses) {
  // A generated relay (seed 1000028): the payload in room 1 with F1, a 1.1 m door only F1 passes,
  // F2 in room 2 and the goal under a beam only F2 passes under. F2's approach finds no path in its
  // roadmap to the payload where it lies; back-propagation puts it down again only where F2's
  // roadmap reaches (its component from where F2 stands), as it does under a beam. Before, every
  // put-down stayed in room 1 and the search failed with "geometric validation failed in every
  // explored state" after 7 expansions.
  coordinator::FamilySpec spec;
  spec.family = "relay";
  spec.seed = 1000028;
  spec.rooms = 2;
  spec.payloads = 1;
  spec.robots = 2;
  spec.steering = "holonomic";
  spec.orientation = 0;
  const std::filesystem::path dir = generateInto(spec, "asymov-relay-hand-over");
  ASSERT_FALSE(dir.empty());
  const auto s = solve((dir / "scene.yaml").string(), (dir / "domain.pddl").string(),
                       (dir / "problem.pddl").string(), {}, 1, 60);
  expectSolved(s, 8, 30);
  EXPECT_GT(s.outcome.stats.relay_backprops, 0u);
  // F1 puts the payload down and F2 takes it from there.
  int put_by_r1 = -1, taken_by_r2 = -1;
  for (std::size_t i = 0; i < s.plan.actions.size(); ++i) {
    const auto& a = s.plan.actions[i];
    if (a.kind == "ungrasp" && a.robot == "r1" && put_by_r1 < 0) put_by_r1 = static_cast<int>(i);
    if (a.kind == "grasp" && a.robot == "r2") taken_by_r2 = static_cast<int>(i);
  }
  EXPECT_GE(put_by_r1, 0);
  EXPECT_GT(taken_by_r2, put_by_r1);
  std::filesystem::remove_all(dir);
}

TEST(BenchmarkProblems, TwoRobotCrateWallIsSolvedByOneRobotAloneWhenTheTeamSearchStalls) {
  // Instance 032 of the random suite: a 3 x 2 crate wall, 2 payloads, 2 robots (holonomic). The team
  // search was still running at 60 s (its choices for both robots interleaved); with one robot the
  // same problem is solved in 0.4 s. After 300 expansions (or 4,000 validations) of the team search, each
  // robot alone takes turns with it (robot_portfolio.h); one of them finds the plan, the other robot never
  // moves.
  coordinator::FamilySpec spec;
  spec.family = "crate-wall";
  spec.seed = 1000035;
  spec.columns = 3;
  spec.rows = 2;
  spec.payloads = 2;
  spec.robots = 2;
  spec.steering = "holonomic";
  spec.orientation = 0;
  const std::filesystem::path dir = generateInto(spec, "asymov-crate-wall-portfolio");
  ASSERT_FALSE(dir.empty());
  PlanningRequest request;
  request.scene_file = (dir / "scene.yaml").string();
  request.domain_file = (dir / "domain.pddl").string();
  request.problem_file = (dir / "problem.pddl").string();
  request.world.seed = 1;
  request.time_limit = 120;
  request.improve = 0;
  const PlanningResult r = runPlanningPipeline(request);
  ASSERT_TRUE(r.plan.has_value()) << r.status.toString();
  EXPECT_TRUE(plan::validatePlan(*r.plan).valid);
  const std::string how = r.plan->statistics.value("portfolio", "");
  EXPECT_NE(how.find(" alone (after the team search ran "), std::string::npos) << how;
  EXPECT_GT(r.stats.expansions, 300u);  // the team's work is counted too
  std::set<std::string> movers;
  for (const auto& a : r.plan->actions) {
    if (!a.robot.empty()) movers.insert(a.robot);
    for (const auto& m : a.motions) movers.insert(m.robot);
  }
  EXPECT_EQ(movers.size(), 1u) << how;
  // Without the portfolio the team search alone is still running when this much search is spent.
  PlanningRequest team_only = request;
  team_only.portfolio.enabled = false;
  team_only.search.max_expansions = r.stats.expansions;
  const PlanningResult t = runPlanningPipeline(team_only);
  EXPECT_FALSE(t.plan.has_value());
  EXPECT_EQ(t.status.code(), StatusCode::kDeadlineExceeded) << t.status.toString();
  std::filesystem::remove_all(dir);
}

TEST(BenchmarkProblems, B6FourRobotsMoveAtTheSameTimeInAValidatedSchedule) {
  // The pipeline's team schedule (partial order, ASAP) passes the independent validator: the plan
  // handed out is the concurrent one, shorter than the sequence. (It fell back to the sequence on
  // every B6 warehouse of four robots: a carry starting 1e-15 s before its grasp ended, and
  // corner passes checked at other robots' sample times.)
  const Warehouse w(4, 12, 4);
  ASSERT_TRUE(w.ok);
  PlanningRequest request;
  request.scene_file = (w.dir / "scene.yaml").string();
  request.domain_file = (w.dir / "domain.pddl").string();
  request.problem_file = (w.dir / "problem.pddl").string();
  request.world.seed = w.seed;
  const PlanningResult r = runPlanningPipeline(request);
  ASSERT_TRUE(r.plan.has_value()) << r.status.toString();
  EXPECT_EQ(r.schedule_warning, "");
  EXPECT_LT(r.plan->makespan(), 0.95 * r.sequential_duration);
  EXPECT_TRUE(plan::validatePlan(*r.plan).valid);
}

TEST(BenchmarkProblems, B6PlanIsTheSameForOneAndThreeHeuristicThreads) {
  // The FF values of an expansion's successors are computed on several threads; each depends only
  // on its state, so the search, its statistics and the plan are those of one thread.
  const Warehouse w(4, 12, 4);
  ASSERT_TRUE(w.ok);
  auto plan = [&](int threads) {
    PlanningRequest request;
    request.scene_file = (w.dir / "scene.yaml").string();
    request.domain_file = (w.dir / "domain.pddl").string();
    request.problem_file = (w.dir / "problem.pddl").string();
    request.world.seed = w.seed;
    request.search.threads = threads;
    return runPlanningPipeline(request);
  };
  const PlanningResult one = plan(1), three = plan(3);
  ASSERT_TRUE(one.plan.has_value()) << one.status.toString();
  ASSERT_TRUE(three.plan.has_value()) << three.status.toString();
  EXPECT_EQ(three.plan->statistics["threads"], 3);
  EXPECT_EQ(one.stats.evaluations, three.stats.evaluations);
  EXPECT_EQ(one.stats.expansions, three.stats.expansions);
  EXPECT_GT(one.stats.evaluations, 3 * one.stats.expansions);  // batches of several states
  EXPECT_EQ(one.plan->actions, three.plan->actions);           // the same steps, motions and times
}

TEST(BenchmarkProblems, B6ApproachNoGraspFollowsIsJustifiedByAReplacementAtTheEnd) {
  // Seed 7 of the (4, 12, 4) warehouse (seed 5 before composites shared their roadmaps): a robot's
  // last motion slides its forks under a box already
  // delivered, and its stand-off pose is in another robot's way later. The repair leaves every step
  // as it was and appends that robot's grasp of the box, a carry and the put-down in the same goal
  // zone (the validator accepts forks under a box only next to its grasp or ungrasp).
  const Warehouse w(4, 12, 4, 7);
  ASSERT_TRUE(w.ok);
  const auto s = w.solve();
  expectSolved(s, 12 * 3, 150);
  EXPECT_GT(s.outcome.stats.regrasped_approaches, 0u);
  const auto& a = s.plan.actions;
  ASSERT_GE(a.size(), 3u);
  const auto& grasp = a[a.size() - 3];
  const auto& carry = a[a.size() - 2];
  const auto& put = a[a.size() - 1];
  EXPECT_EQ(grasp.kind, "grasp");
  EXPECT_EQ(carry.kind, "goto");
  EXPECT_EQ(put.kind, "ungrasp");
  EXPECT_EQ(grasp.object, put.object);
  EXPECT_EQ(grasp.robot, put.robot);
  // Put down where the goal wants it: "(ungrasp r b r-b p_from p_goal-b_b p_after)".
  EXPECT_NE(put.pddl.find(" p_goal-" + put.object + "_" + put.object + " "), std::string::npos) << put.pddl;
}

}  // namespace
}  // namespace asymov::hybrid
