// A robot's motion limits checked on its timed waypoints: translational speed and yaw rate between
// consecutive waypoints, and for a car-like (reeds_shepp) robot the turning radius (no turning on the
// spot) and no sideways motion (each step along the robot's heading, forwards or backwards).
#pragma once

#include <string>
#include <vector>

#include "asymov/plan/plan_file.h"

namespace asymov::plan::internal {

struct LimitTolerances {
  double relative = 1e-6;          // speed, yaw rate and curvature may exceed their limit by this fraction
  double lateral = 0.02;           // radians: a car-like step's direction off its mean heading
  double length = 1e-6;            // metres: steps shorter than this are turns on the spot
  double direction_length = 1e-3;  // metres: shorter steps are not checked for sideways motion
};

// One message per violated limit (the first waypoint step that violates it), e.g. "f1 moves at
// 91.03 m/s between t=1.200 and t=1.210, above its max_speed 1.000 m/s". Nothing when the body's
// limits are unknown (a version-1 plan file).
std::vector<std::string> checkMotionLimits(const BodyInfo& robot, const BodyMotion& motion,
                                           const LimitTolerances& tolerances = {});

}  // namespace asymov::plan::internal
