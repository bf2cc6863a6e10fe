// Plan quality of the benchmark suite (issue 18): every problem planned once, for one fixed seed,
// through the whole pipeline (search, shortening, extraction, schedule, independent validation),
// and the plan handed out has no motion that goes nowhere, no object picked up and put back where
// it was, and every robot free (holding nothing) at the end.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include "asymov/hybrid/planning_pipeline.h"
#include "asymov/plan/plan_validator.h"
#include "bench_gen.h"
#include "test_support.h"

namespace asymov::hybrid {
namespace {

using testing::source;

// Distance travelled by a motion (translation, plus rotation weighted as a 1 m lever).
double motionLength(const plan::BodyMotion& m) {
  double total = 0;
  for (std::size_t i = 1; i < m.waypoints.size(); ++i) {
    const auto& a = m.waypoints[i - 1];
    const auto& b = m.waypoints[i];
    total += std::hypot(b.x - a.x, b.y - a.y) + std::abs(std::remainder(b.yaw - a.yaw, 2 * M_PI));
  }
  return total;
}

void expectPlanOfQuality(const std::string& scene, const std::string& domain, const std::string& problem,
                         std::uint64_t seed) {
  PlanningRequest request;
  request.scene_file = scene;
  request.domain_file = domain;
  request.problem_file = problem;
  request.world.seed = seed;
  request.time_limit = 60;
  const PlanningResult r = runPlanningPipeline(request);
  ASSERT_TRUE(r.plan.has_value()) << r.status.toString();
  const plan::PlanFile& p = *r.plan;
  EXPECT_TRUE(plan::validatePlan(p).valid);

  std::map<std::string, plan::Waypoint> robot_at;  // where each robot is
  for (const auto& b : p.bodies) {
    if (b.kind == "robot") robot_at[b.name] = {0, b.initial.x, b.initial.y, b.initial.yaw};
  }
  std::map<std::string, std::string> holding;       // robot -> object
  std::map<std::string, plan::Waypoint> picked_at;  // robot's pose at the grasp
  for (const auto& a : p.actions) {
    if (a.kind == "goto") {
      ASSERT_EQ(a.motions.size(), 1u);
      EXPECT_GT(motionLength(a.motions.front()), 1e-3) << "a motion that goes nowhere: " << a.pddl;
      robot_at[a.motions.front().robot] = a.motions.front().waypoints.back();
    } else if (a.kind == "grasp") {
      EXPECT_EQ(holding.count(a.robot), 0u) << a.pddl;
      holding[a.robot] = a.object;
      picked_at[a.robot] = robot_at[a.robot];
    } else if (a.kind == "ungrasp") {
      ASSERT_EQ(holding[a.robot], a.object) << a.pddl;
      holding.erase(a.robot);
      // The robot puts the object down where it took it from: the pair cancels out.
      const auto& from = picked_at[a.robot];
      const auto& to = robot_at[a.robot];
      EXPECT_FALSE(std::hypot(to.x - from.x, to.y - from.y) < 1e-2 &&
                   std::abs(std::remainder(to.yaw - from.yaw, 2 * M_PI)) < 1e-2)
          << a.object << " put back where " << a.robot << " took it from: " << a.pddl;
    }
  }
  for (const auto& [robot, object] : holding)
    ADD_FAILURE() << robot << " still holds " << object << " at the end of the plan";
}

void expectBenchmarkOfQuality(const std::string& folder, const std::string& scene = "scene.yaml",
                              std::uint64_t seed = 1) {
  expectPlanOfQuality(source("problems/" + folder + "/" + scene),
                      source("problems/" + folder + "/domain.pddl"),
                      source("problems/" + folder + "/problem.pddl"), seed);
}

TEST(PlanQuality, B1) { expectBenchmarkOfQuality("b1"); }
TEST(PlanQuality, B1CarLike) { expectBenchmarkOfQuality("b1", "scene-carlike.yaml"); }
TEST(PlanQuality, B2) { expectBenchmarkOfQuality("b2", "scene.yaml", 9); }
TEST(PlanQuality, B3) { expectBenchmarkOfQuality("b3", "scene.yaml", 2); }
TEST(PlanQuality, B4) { expectBenchmarkOfQuality("b4"); }
TEST(PlanQuality, B5) { expectBenchmarkOfQuality("b5"); }
TEST(PlanQuality, B7) { expectBenchmarkOfQuality("b7"); }

TEST(PlanQuality, B6TwoRobotsFourBoxes) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "asymov-plan-quality-b6-2-4-2";
  coordinator::WarehouseSpec spec;
  spec.robots = 2;
  spec.boxes = 4;
  spec.rooms = 2;
  spec.seed = 1;
  ASSERT_TRUE(coordinator::writeWarehouse(spec, dir.string()).isOk());
  expectPlanOfQuality((dir / "scene.yaml").string(), (dir / "domain.pddl").string(),
                      (dir / "problem.pddl").string(), spec.seed);
  std::filesystem::remove_all(dir);
}

// The team schedule overlaps the motions of robots whose swept volumes meet but that are never
// there at the same time: on B1, F1 drives towards the flat box while F2 still carries it away and
// drives to the big box (with each motion waiting for every interfering one, F1 set off only once F2
// had stopped: 0.93 of the sequential duration; overlapping, 0.76). The validator accepts it.
TEST(PlanQuality, B1TeamScheduleOverlapsInterferingMotions) {
  PlanningRequest request;
  request.scene_file = source("problems/b1/scene.yaml");
  request.domain_file = source("problems/b1/domain.pddl");
  request.problem_file = source("problems/b1/problem.pddl");
  request.world.seed = 1;
  request.time_limit = 60;
  const PlanningResult r = runPlanningPipeline(request);
  ASSERT_TRUE(r.plan.has_value()) << r.status.toString();
  const plan::PlanFile& p = *r.plan;
  EXPECT_TRUE(plan::validatePlan(p).valid);
  EXPECT_EQ(p.statistics["schedule"], "overlapping") << p.statistics.dump();
  EXPECT_GT(p.statistics["schedule_overlaps"].get<int>(), 0);
  const double waiting = p.statistics["makespan_without_overlaps"].get<double>();
  EXPECT_LT(p.makespan(), waiting - 1.0);
  EXPECT_LE(p.makespan(), 0.8 * r.sequential_duration);
  // Some motion of one robot runs while a motion of the other runs.
  bool concurrent = false;
  for (const auto& a : p.actions) {
    for (const auto& b : p.actions) {
      if (a.kind == "goto" && b.kind == "goto" && a.motions[0].robot != b.motions[0].robot &&
          a.start < b.end && b.start < a.end)
        concurrent = true;
    }
  }
  EXPECT_TRUE(concurrent);
}

// The anytime improvement phase (PlanningRequest::improve): weighted-A* restarts on the grown
// roadmaps, bounded below the best plan. On B2-B4 seeds 1-3 it never makes a plan longer, its plans
// pass the validator, and it shortens some: B2 seed 2 37 -> 21 actions, B3 seed 1 29 -> 24, B4 40 -> 28
// when it was written. Off (improve = 0), the first plan is the plan.
TEST(PlanQuality, ImprovementPhaseShortensPlansAndNeverLengthensThem) {
  int shortened = 0;
  for (const char* folder : {"b2", "b3", "b4"}) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      PlanningRequest request;
      request.scene_file = source(std::string("problems/") + folder + "/scene.yaml");
      request.domain_file = source(std::string("problems/") + folder + "/domain.pddl");
      request.problem_file = source(std::string("problems/") + folder + "/problem.pddl");
      request.world.seed = seed;
      request.time_limit = 60;
      const PlanningResult improved = runPlanningPipeline(request);
      request.improve = 0;
      const PlanningResult first = runPlanningPipeline(request);
      ASSERT_TRUE(improved.plan.has_value())
          << folder << " seed " << seed << ": " << improved.status.toString();
      ASSERT_TRUE(first.plan.has_value()) << folder << " seed " << seed << ": " << first.status.toString();
      EXPECT_TRUE(plan::validatePlan(*improved.plan).valid);
      const auto& stats = improved.plan->statistics["improvement"];
      EXPECT_EQ(first.plan->statistics["improvement"]["rounds"], 0);
      // The same first plan, then only shorter ones (or as short and quicker).
      EXPECT_EQ(stats["actions_before"].get<std::size_t>(), first.plan->actions.size())
          << folder << " " << seed;
      EXPECT_LE(improved.plan->actions.size(), first.plan->actions.size()) << folder << " seed " << seed;
      if (improved.plan->actions.size() == first.plan->actions.size()) {
        EXPECT_LE(improved.sequential_duration, first.sequential_duration + 1e-6)
            << folder << " seed " << seed;
      }
      if (stats["improvements"].get<int>() > 0) {
        EXPECT_GT(stats["rounds"].get<int>(), 0);
        if (improved.plan->actions.size() < first.plan->actions.size()) ++shortened;
      }
    }
  }
  EXPECT_GE(shortened, 2);
}

}  // namespace
}  // namespace asymov::hybrid
