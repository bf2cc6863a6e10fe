// The scene and the plan as RViz 2 markers (visualization_msgs/MarkerArray) in the stamping's frame,
// stamped with its origin (the time of publication).
#pragma once

#include <visualization_msgs/msg/MarkerArray.h>

#include "asymov/geometry/scene.h"
#include "asymov/plan/plan_file.h"
#include "asymov/ros2/messages.h"
#include "internal/dds_conversions.h"

namespace asymov::ros2::internal {

// DELETEALL, then ns "obstacles", "objects", "robots" (shapes at the initial poses) and "regions".
visualization_msgs::msg::MarkerArray sceneMarkers(const geometry::Scene& scene,
                                                  const Stamping& stamping = {});

// DELETEALL, then ns "paths" (a LINE_STRIP per entry of `paths`), "placements" (objects' shapes at
// their final poses) and "goals" (goal regions).
visualization_msgs::msg::MarkerArray planMarkers(const plan::PlanFile& plan,
                                                 const std::vector<RobotPath>& paths,
                                                 const Stamping& stamping = {});

}  // namespace asymov::ros2::internal
