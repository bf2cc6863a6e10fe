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

inline std::string source(const std::string& relative) {
  return std::string(ASYMOV_SOURCE_DIR) + "/" + relative;
}

struct Solved {
  SearchOutcome outcome;
  plan::PlanFile plan;
  plan::ValidationReport report;
};

// A world model of a problem and what it was made from (the binding refers to the scene and the
// task: they live as long as the model).
struct Loaded {
  geometry::Scene scene;
  std::shared_ptr<const symbolic::GroundTask> task;
  std::shared_ptr<const geometry::CollisionWorld> world;
  std::shared_ptr<const DomainBinding> binding;
  std::unique_ptr<WorldModel> model;
};

// nullptr, with the diagnostics as test failures, if the problem does not load.
inline std::unique_ptr<Loaded> loadModel(const std::string& scene_file, const std::string& domain_file,
                                         const std::string& problem_file, std::uint64_t seed = 1) {
  Diagnostics d;
  auto l = std::make_unique<Loaded>();
  auto scene = geometry::loadScene(scene_file, d);
  EXPECT_TRUE(scene.isOk()) << d.toString();
  auto task = symbolic::loadTask(domain_file, problem_file, d);
  EXPECT_TRUE(task.isOk()) << d.toString();
  if (!scene.isOk() || !task.isOk()) return nullptr;
  l->scene = std::move(*scene);
  l->task = *task;
  auto world = geometry::CollisionWorld::create(l->scene);
  EXPECT_TRUE(world.isOk());
  if (!world.isOk()) return nullptr;
  l->world = *world;
  auto binding = DomainBinding::create(*l->task, l->scene, *l->world, problem_file, d);
  EXPECT_TRUE(binding.isOk()) << d.toString();
  if (!binding.isOk()) return nullptr;
  l->binding = *binding;
  WorldSettings ws;
  ws.seed = seed;
  l->model = std::make_unique<WorldModel>(l->scene, l->world, l->task, l->binding, ws);
  return l;
}

inline Solved solve(const std::string& scene_file, const std::string& domain_file,
                    const std::string& problem_file, SearchSettings settings = {}, std::uint64_t seed = 1,
                    double time_limit = 120) {
  Solved s;
  auto loaded = loadModel(scene_file, domain_file, problem_file, seed);
  if (loaded == nullptr) return s;
  WorldModel& model = *loaded->model;
  s.outcome = hybridSearch(model, settings, Deadline::in(std::chrono::duration<double>(time_limit)));
  if (s.outcome.status.isOk()) {
    s.plan = buildPlan(model, s.outcome, {scene_file, domain_file, problem_file, seed});
    s.report = plan::validatePlan(s.plan);
  }
  return s;
}

}  // namespace asymov::hybrid::testing
