// The plan's world against the files it was made from: workspace bounds, obstacles, bodies (shapes,
// initial poses, motion limits), grasps, the regions of symbolic actions' places (against the scene)
// and the goals (against the problem's goal facts on specific positions). A plan that leaves out an
// obstacle or a goal, or moves a body's initial pose, is not the plan of that problem.
#pragma once

#include <string>
#include <vector>

#include "asymov/geometry/scene.h"
#include "asymov/plan/plan_file.h"

namespace asymov::plan::internal {

// What the problem's goal facts ask geometrically (the planner's reading, hybrid::buildPlan):
// (on OBJECT P) with (is-specific-pos P REGION) -> OBJECT's footprint in REGION; (on BODY P) with
// (is-specific-pos P init) -> BODY back at its initial pose.
struct GoalFact {
  std::string body, position, region;  // region empty: back at the initial pose
};

// One message per difference, e.g. "world: obstacle wall-3 of the scene (problems/b1/scene.yaml) is
// missing from the plan".
// `tolerance`: for numbers copied from the scene; a goal pose may allow at most `pose_tolerance` m and
// `yaw_tolerance` rad (the yaw checked) around the initial pose.
std::vector<std::string> compareWorld(const PlanFile& plan, const geometry::Scene& scene,
                                      const std::vector<GoalFact>* goal_facts, double tolerance,
                                      double pose_tolerance, double yaw_tolerance);

}  // namespace asymov::plan::internal
