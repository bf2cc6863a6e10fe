// Plan extraction (aSyMov §2.3 post-processing): walks the solution's geometric states, shortens each
// robot's trajectory (shortcutting that keeps validity against the bodies placed at that time), times
// it under the robot's speed limits action after action, and fills a self-contained PlanFile.
#pragma once

#include <string>

#include "asymov/hybrid/hybrid_search.h"
#include "asymov/plan/plan_file.h"

namespace asymov::hybrid {

struct PlanInputs {
  std::string scene_file, domain_file, problem_file;
  std::uint64_t seed = 1;
  int shortcut_iterations = 60;
};

plan::PlanFile buildPlan(WorldModel& model, const SearchOutcome& outcome, const PlanInputs& inputs);

}  // namespace asymov::hybrid
