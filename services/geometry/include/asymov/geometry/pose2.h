// Pose2: a planar configuration (x, y, yaw) of a robot base or an object, and its composition.
#pragma once

#include <cmath>

namespace asymov::geometry {

inline double normalizeAngle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a < 0) a += 2.0 * M_PI;
  return a - M_PI;
}

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  // this ∘ other: `other` expressed in this frame, returned in the world frame.
  Pose2 compose(const Pose2& other) const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {x + c * other.x - s * other.y, y + s * other.x + c * other.y, normalizeAngle(yaw + other.yaw)};
  }
  Pose2 inverse() const {
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {-c * x - s * y, s * x - c * y, normalizeAngle(-yaw)};
  }
  bool operator==(const Pose2&) const = default;
};

// Euclidean distance of the positions.
// sqrt, not std::hypot: glibc's hypot guards against overflow at several times the cost (metres
// never overflow), and this is on the hot path of every lazy check.
inline double distance(const Pose2& a, const Pose2& b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return std::sqrt(dx * dx + dy * dy);
}
// Absolute yaw difference in [0, pi].
inline double angleDistance(const Pose2& a, const Pose2& b) {
  return std::fabs(normalizeAngle(a.yaw - b.yaw));
}

}  // namespace asymov::geometry
