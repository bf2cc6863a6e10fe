// Test helpers: load a scene + PDDL problem, run the hybrid search, build and validate the plan.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "asymov/geometry/scene_loader.h"
#include "asymov/hybrid/hybrid_search.h"
#include "asymov/hybrid/plan_builder.h"
#include "asymov/plan/plan_validator.h"
#include "asymov/symbolic/task.h"

namespace asymov::hybrid::testing {

inline std::string source(const std::string& relative) { return std::string(ASYMOV_SOURCE_DIR) + "/" + relative; }

struct Solved {
  SearchOutcome outcome;
  plan::PlanFile plan;
  plan::ValidationReport report;
};

inline Solved solve(const std::string& scene_file, const std::string& domain_file, const std::string& problem_file,
                    SearchSettings settings = {}, std::uint64_t seed = 1, double time_limit = 120) {
  Diagnostics d;
  auto scene = geometry::loadScene(scene_file, d);
  EXPECT_TRUE(scene.isOk()) << d.toString();
  auto task = symbolic::loadTask(domain_file, problem_file, d);
  EXPECT_TRUE(task.isOk()) << d.toString();
  auto world = geometry::CollisionWorld::create(*scene);
  EXPECT_TRUE(world.isOk());
  auto binding = DomainBinding::create(**task, *scene, **world, problem_file, d);
  EXPECT_TRUE(binding.isOk()) << d.toString();
  WorldSettings ws;
  ws.seed = seed;
  WorldModel model(*scene, *world, *task, *binding, ws);
  Solved s;
  s.outcome = hybridSearch(model, settings, Deadline::in(std::chrono::duration<double>(time_limit)));
  if (s.outcome.status.isOk()) {
    s.plan = buildPlan(model, s.outcome, {scene_file, domain_file, problem_file, seed});
    s.report = plan::validatePlan(s.plan);
  }
  return s;
}

}  // namespace asymov::hybrid::testing
