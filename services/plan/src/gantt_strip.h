// Gantt strip of a plan's schedule for the SVG picture: one row per robot, one bar per timed action
// (goto, grasp, ungrasp, symbolic) from its start to its end time, labelled with the action number,
// over a time axis in seconds. Shows which robots move at the same time (issue 6, team schedule).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "asymov/plan/plan_file.h"

namespace asymov::plan::internal {

struct GanttBar {
  int action = 0;     // index in plan.actions
  std::string robot;  // the row
  double start = 0, end = 0;
};

// The robot an action belongs to: the moving robot of a goto, the robot of a grasp/ungrasp, the first
// robot named in a symbolic action's PDDL text ("" if none).
std::string actionRobot(const PlanFile& plan, const PlanAction& action);
// One bar per action that belongs to a robot, in plan order.
std::vector<GanttBar> ganttBars(const PlanFile& plan);

// The strip as SVG elements, drawn at (x0, y0) over `width` pixels; returns its height in `height`.
// Bars take the robot's colour from `robot_colour` (grey if absent).
std::string renderGanttStrip(const PlanFile& plan, const std::map<std::string, std::string>& robot_colour,
                             double x0, double y0, double width, double& height);

}  // namespace asymov::plan::internal
