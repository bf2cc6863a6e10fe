// Shortcutting and time parameterisation of roadmap paths.
#include "asymov/roadmap/path_processing.h"

#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>

namespace asymov::roadmap {

double pathLength(const SteeringSpace& steering, std::span<const Pose2> waypoints) {
  double length = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i)
    length += steering.distance(waypoints[i - 1], waypoints[i]);
  return length;
}

Path shortcut(const Roadmap& roadmap, const Path& path, std::span<const geometry::PlacedBody> others,
              int iterations, std::uint64_t seed, std::span<const BodyId> allow_overlap_with) {
  Path out = path;
  if (out.waypoints.size() < 3 || iterations <= 0) return out;
  const SteeringSpace& steering = roadmap.steering();
  ompl::RNG rng(static_cast<std::uint_fast32_t>(seed ^ (seed >> 32)));
  std::vector<Pose2>& w = out.waypoints;
  // Cumulative length along the waypoints, recomputed after every accepted shortcut.
  std::vector<double> cumulative;
  auto recompute = [&] {
    cumulative.assign(w.size(), 0.0);
    for (std::size_t i = 1; i < w.size(); ++i)
      cumulative[i] = cumulative[i - 1] + steering.distance(w[i - 1], w[i]);
  };
  recompute();
  for (int it = 0; it < iterations && w.size() >= 3; ++it) {
    auto i = static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(w.size()) - 1));
    auto j = static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(w.size()) - 1));
    if (i > j) std::swap(i, j);
    if (j - i < 2) continue;
    const double direct = steering.distance(w[i], w[j]);
    if (direct >= cumulative[j] - cumulative[i] - 1e-6) continue;
    if (!roadmap.curveValid(w[i], w[j], others, allow_overlap_with)) continue;
    std::vector<Pose2> curve = steering.interpolate(w[i], w[j]);
    std::vector<Pose2> next(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(i));
    next.insert(next.end(), curve.begin(), curve.end());
    next.insert(next.end(), w.begin() + static_cast<std::ptrdiff_t>(j) + 1, w.end());
    w = std::move(next);
    recompute();
  }
  out.length = cumulative.back();
  // Keep the roadmap nodes that are still waypoints (start and goal always are).
  std::vector<NodeId> kept;
  for (std::size_t k = 0; k < path.nodes.size(); ++k) {
    const NodeId id = path.nodes[k];
    const bool endpoint = k == 0 || k + 1 == path.nodes.size();
    if (endpoint || std::find(w.begin(), w.end(), roadmap.node(id)) != w.end()) kept.push_back(id);
  }
  out.nodes = std::move(kept);
  return out;
}

std::vector<TimedPose> timeParameterize(const Path& path, double max_speed, double max_yaw_rate, double t0) {
  std::vector<TimedPose> out;
  out.reserve(path.waypoints.size());
  double t = t0;
  for (std::size_t i = 0; i < path.waypoints.size(); ++i) {
    if (i > 0) {
      const Pose2& a = path.waypoints[i - 1];
      const Pose2& b = path.waypoints[i];
      double dt = 0.0;
      if (max_speed > 0.0) dt = std::max(dt, geometry::distance(a, b) / max_speed);
      if (max_yaw_rate > 0.0) dt = std::max(dt, geometry::angleDistance(a, b) / max_yaw_rate);
      t += dt;
    }
    out.push_back({t, path.waypoints[i]});
  }
  return out;
}

}  // namespace asymov::roadmap
