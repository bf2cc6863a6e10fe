// SVG picture of a plan, like Fig. 2 of the aSyMov paper: top view of the workspace with obstacles,
// bodies' initial (outline) and final poses, each robot's trajectory in its own colour (the colours of
// the HTML viewer and the ROS 2 markers), numbered action labels, goal regions, a scale bar and a
// legend, the action list, a Gantt strip of the schedule, and below it one small panel per action
// (world at that step, moving body path) for plans of up to 24 actions.
#pragma once

#include <string>

#include "asymov/core/status.h"
#include "asymov/plan/plan_file.h"

namespace asymov::plan {

struct SvgOptions {
  double main_width_px = 1000.0;  // width of the top view
  int panels_per_row = 4;         // small per-action panels below the top view
  bool action_panels = true;
  int max_action_panels = 24;  // more actions than this: no panels (the HTML viewer animates them)
  bool gantt_strip = true;     // the schedule: one row per robot, a bar per timed action
};

// The SVG document as text.
std::string renderPlanSvg(const PlanFile& plan, const SvgOptions& options = {});

Status writePlanSvg(const PlanFile& plan, const std::string& path, const SvgOptions& options = {});

}  // namespace asymov::plan
