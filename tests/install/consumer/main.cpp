// plan_with_asymov SCENE DOMAIN PROBLEM: plans with the installed asymov libraries (the embedded
// pipeline of asymov::hybrid), re-checks the plan with asymov::plan's validator and prints
// "actions N valid 1" — what tests/install/install_consumer_test.sh expects.
#include <cstdio>

#include "asymov/core/version.h"
#include "asymov/hybrid/planning_pipeline.h"
#include "asymov/plan/plan_validator.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: plan_with_asymov SCENE DOMAIN PROBLEM\n");
    return 2;
  }
  asymov::hybrid::PlanningRequest request;
  request.scene_file = argv[1];
  request.domain_file = argv[2];
  request.problem_file = argv[3];
  request.time_limit = 60;
  const asymov::hybrid::PlanningResult result = asymov::hybrid::runPlanningPipeline(request);
  if (!result.plan) {
    std::fprintf(stderr, "no plan (exit %d): %s %s\n", result.exit_code, result.status.toString().c_str(),
                 result.diagnostics.c_str());
    return result.exit_code == 0 ? 1 : result.exit_code;
  }
  const asymov::plan::ValidationReport report = asymov::plan::validatePlan(*result.plan);
  std::printf("asymov %s: actions %zu valid %d\n", asymov::kVersion, result.plan->actions.size(),
              report.valid ? 1 : 0);
  return report.valid ? 0 : 12;
}
