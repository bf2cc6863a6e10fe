// The scene and the plan as RViz 2 markers (visualization_msgs/MarkerArray, frame "map").
#pragma once

#include <visualization_msgs/msg/MarkerArray.h>

#include "asymov/geometry/scene.h"
#include "asymov/plan/plan_file.h"
#include "asymov/ros2/messages.h"

namespace asymov::ros2::internal {

// DELETEALL, then ns "obstacles", "objects", "robots" (shapes at the initial poses) and "regions".
visualization_msgs::msg::MarkerArray sceneMarkers(const geometry::Scene& scene);

// DELETEALL, then ns "paths" (a LINE_STRIP per entry of `paths`), "placements" (objects' shapes at
// their final poses) and "goals" (goal regions).
visualization_msgs::msg::MarkerArray planMarkers(const plan::PlanFile& plan,
                                                 const std::vector<RobotPath>& paths);

}  // namespace asymov::ros2::internal
