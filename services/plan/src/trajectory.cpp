// Interpolation and bounded-step re-sampling of timed planar trajectories.
#include "asymov/plan/trajectory.h"

#include <algorithm>
#include <cmath>

namespace asymov::plan {

using geometry::normalizeAngle;
using geometry::Pose2;

geometry::Pose2 poseAt(const std::vector<Waypoint>& waypoints, double t) {
  if (t <= waypoints.front().t) return toPose(waypoints.front());
  if (t >= waypoints.back().t) return toPose(waypoints.back());
  // First waypoint with time > t; the segment is [it - 1, it].
  auto it = std::upper_bound(waypoints.begin(), waypoints.end(), t,
                             [](double value, const Waypoint& w) { return value < w.t; });
  const Waypoint& b = *it;
  const Waypoint& a = *(it - 1);
  const double span = b.t - a.t;
  const double u = span > 0.0 ? (t - a.t) / span : 1.0;
  return {a.x + u * (b.x - a.x), a.y + u * (b.y - a.y),
          normalizeAngle(a.yaw + u * normalizeAngle(b.yaw - a.yaw))};
}

std::vector<double> resampleTimes(const std::vector<Waypoint>& waypoints, double max_step,
                                  double max_angle_step) {
  std::vector<double> times;
  if (waypoints.empty()) return times;
  times.push_back(waypoints.front().t);
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const Waypoint& a = waypoints[i - 1];
    const Waypoint& b = waypoints[i];
    const double dist = std::hypot(b.x - a.x, b.y - a.y);
    const double turn = std::fabs(normalizeAngle(b.yaw - a.yaw));
    double n = 1.0;
    if (max_step > 0.0) n = std::max(n, std::ceil(dist / max_step));
    if (max_angle_step > 0.0) n = std::max(n, std::ceil(turn / max_angle_step));
    const auto steps = static_cast<std::size_t>(std::min(n, 1e7));
    for (std::size_t k = 1; k < steps; ++k) times.push_back(a.t + (b.t - a.t) * static_cast<double>(k) / n);
    times.push_back(b.t);
  }
  return times;
}

double pathLength(const std::vector<Waypoint>& waypoints) {
  double length = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i)
    length += std::hypot(waypoints[i].x - waypoints[i - 1].x, waypoints[i].y - waypoints[i - 1].y);
  return length;
}

}  // namespace asymov::plan
