// Path post-processing: random shortcutting that keeps validity (static environment, other bodies,
// and the car-like constraint, since shortcuts are steering curves), and time parameterisation of a
// path under a robot's speed limits.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "asymov/geometry/collision_world.h"
#include "asymov/roadmap/roadmap.h"

namespace asymov::roadmap {

// Tries `iterations` random shortcuts between two waypoints of the path: the steering curve between
// them replaces the stretch in between when it is shorter and valid against the static environment and
// `others`. Reproducible for a seed. The result's nodes are the input nodes still on the path.
Path shortcut(const Roadmap& roadmap, const Path& path, std::span<const geometry::PlacedBody> others,
              int iterations, std::uint64_t seed, std::span<const BodyId> allow_overlap_with = {});

// Length of a dense path measured with the roadmap's steering metric between consecutive waypoints.
double pathLength(const SteeringSpace& steering, std::span<const Pose2> waypoints);

struct TimedPose {
  double t;
  Pose2 pose;
};
// Times for each waypoint: consecutive waypoints take the longer of distance / max_speed and
// |yaw change| / max_yaw_rate (constant-velocity segments, no acceleration limits). A non-positive
// limit means no limit on that component. First waypoint at t0.
std::vector<TimedPose> timeParameterize(const Path& path, double max_speed, double max_yaw_rate, double t0);

}  // namespace asymov::roadmap
