// The plan viewer: one self-contained HTML file (no network) that animates a plan — every robot and
// carried object along its timed trajectory over the obstacles and goal regions, a time slider,
// play/pause and speed, the team's Gantt chart and the action list highlighted in step.
// `asymov view PLAN.json -o plan.html`. The poses it shows are the keyframes written here from the
// plan's world timeline (the validator's), interpolated linearly by the page.
#pragma once

#include <map>
#include <string>

#include "asymov/core/status.h"
#include "asymov/geometry/pose2.h"
#include "asymov/plan/plan_file.h"

namespace asymov::plan {

// The HTML document as text.
std::string renderPlanHtml(const PlanFile& plan);

Status writePlanHtml(const PlanFile& plan, const std::string& path);

// Where every body of the plan is at time t (the same world timeline the viewer's keyframes and the
// validator use): body name -> pose.
std::map<std::string, geometry::Pose2> bodyPosesAt(const PlanFile& plan, double t);

}  // namespace asymov::plan
