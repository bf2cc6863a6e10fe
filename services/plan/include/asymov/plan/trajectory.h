// Timed planar trajectories: interpolation between waypoints and re-sampling at bounded steps. Shared
// by the validator and the SVG renderer; the planner may use it to time and densify paths.
#pragma once

#include <vector>

#include "asymov/geometry/pose2.h"
#include "asymov/plan/plan_file.h"

namespace asymov::plan {

inline geometry::Pose2 toPose(const Waypoint& w) { return {w.x, w.y, w.yaw}; }

// Pose at time t: linear in x, y and in yaw along the shorter arc; clamped to the first/last waypoint
// outside [front.t, back.t]. `waypoints` must be non-empty and sorted by t.
geometry::Pose2 poseAt(const std::vector<Waypoint>& waypoints, double t);

// Sample times covering [front.t, back.t]: every waypoint time, plus enough evenly spaced times in each
// segment that consecutive samples differ by at most max_step metres and max_angle_step radians.
std::vector<double> resampleTimes(const std::vector<Waypoint>& waypoints, double max_step,
                                  double max_angle_step);

// Sum of the xy distances between consecutive waypoints.
double pathLength(const std::vector<Waypoint>& waypoints);

}  // namespace asymov::plan
