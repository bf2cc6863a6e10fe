// Motion limits of a robot on its timed waypoints.
#include "motion_limits.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "asymov/geometry/pose2.h"
#include "number_text.h"

namespace asymov::plan::internal {

namespace {

std::string between(const Waypoint& a, const Waypoint& b) {
  return "between t=" + num(a.t) + " and t=" + num(b.t) + " (waypoints at (" + num(a.x) + ", " + num(a.y) +
         ", " + num(a.yaw) + ") and (" + num(b.x) + ", " + num(b.y) + ", " + num(b.yaw) + "))";
}

}  // namespace

std::vector<std::string> checkMotionLimits(const BodyInfo& robot, const BodyMotion& motion,
                                           const LimitTolerances& tol) {
  std::vector<std::string> out;
  const bool car = robot.steering == "reeds_shepp" && robot.turning_radius > 0;
  bool speed_reported = false, yaw_reported = false, radius_reported = false, lateral_reported = false;
  const auto& w = motion.waypoints;
  for (std::size_t k = 1; k < w.size(); ++k) {
    const Waypoint& a = w[k - 1];
    const Waypoint& b = w[k];
    const double dt = b.t - a.t;
    if (!(dt > 0)) continue;  // reported by the validator (times must increase)
    const double d = std::hypot(b.x - a.x, b.y - a.y);
    const double dyaw = geometry::normalizeAngle(b.yaw - a.yaw);
    if (robot.max_speed > 0 && !speed_reported && d / dt > robot.max_speed * (1 + tol.relative)) {
      out.push_back(robot.name + " moves at " + num(d / dt) + " m/s " + between(a, b) +
                    ", above its max_speed " + num(robot.max_speed) + " m/s");
      speed_reported = true;
    }
    if (robot.max_yaw_rate > 0 && !yaw_reported &&
        std::abs(dyaw) / dt > robot.max_yaw_rate * (1 + tol.relative)) {
      out.push_back(robot.name + " turns at " + num(std::abs(dyaw) / dt) + " rad/s " + between(a, b) +
                    ", above its max_yaw_rate " + num(robot.max_yaw_rate) + " rad/s");
      yaw_reported = true;
    }
    if (!car) continue;
    if (d <= tol.length) {
      if (std::abs(dyaw) > tol.length && !radius_reported) {
        out.push_back(robot.name + " (car-like) turns on the spot by " + num(std::abs(dyaw)) + " rad " +
                      between(a, b) + "; its turning radius is " + num(robot.turning_radius) + " m");
        radius_reported = true;
      }
      continue;
    }
    // The radius of the arc through both waypoints tangent to both headings: chord = 2 R sin(dyaw / 2).
    const double radius = std::abs(dyaw) > 0 ? d / (2 * std::sin(std::abs(dyaw) / 2)) : HUGE_VAL;
    if (!radius_reported && radius * (1 + tol.relative) < robot.turning_radius) {
      out.push_back(robot.name + " (car-like) turns with radius " + num(radius) + " m " + between(a, b) +
                    ", below its turning_radius " + num(robot.turning_radius) + " m");
      radius_reported = true;
    }
    // The chord of an arc is along the arc's mean heading (forwards or backwards).
    const double heading = a.yaw + dyaw / 2;
    const double chord = std::atan2(b.y - a.y, b.x - a.x);
    const double off = std::abs(geometry::normalizeAngle(chord - heading));
    const double lateral = std::min(off, std::numbers::pi - off);
    if (!lateral_reported && d > tol.direction_length && lateral > tol.lateral) {
      out.push_back(robot.name + " (car-like) moves sideways, " + num(lateral) + " rad off its heading, " +
                    between(a, b));
      lateral_reported = true;
    }
  }
  return out;
}

}  // namespace asymov::plan::internal
