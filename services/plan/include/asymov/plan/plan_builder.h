// Helpers for whoever fills a PlanFile (the hybrid search): the static part of a plan from a scene,
// and final poses computed by replaying the actions.
#pragma once

#include <string>

#include "asymov/geometry/scene.h"
#include "asymov/plan/plan_file.h"

namespace asymov::plan {

// Workspace, obstacles, bodies (robots then objects, robots with their motion limits; final pose =
// initial), grasps and file names
// from a loaded scene. Actions, goals, ipc_plan and statistics are left empty.
PlanFile planSkeleton(const geometry::Scene& scene, const std::string& domain_file = {},
                      const std::string& problem_file = {});

// Sets every body's final_pose by replaying the motions, grasps and ungrasps (objects follow their
// carrier at the transform found at grasp time). Does not check anything: validatePlan does.
void setFinalPoses(PlanFile& plan);

// Appends a goal: `body`'s footprint inside `region`.
void addGoalRegion(PlanFile& plan, const std::string& body, const geometry::Region& region);

}  // namespace asymov::plan
