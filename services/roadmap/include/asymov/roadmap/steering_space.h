// SteeringSpace: the local planner of a roadmap. Wraps OMPL's SE(2) state space (holonomic base) or
// its Reeds–Shepp state space (car-like base, Reeds & Shepp 1990) for distances and for interpolating
// an edge into poses at most `resolution` metres and `max_yaw_step` radians apart.
#pragma once

#include <memory>
#include <vector>

#include "asymov/geometry/pose2.h"
#include "asymov/geometry/scene.h"

namespace ompl::base {
class StateSpace;
}

namespace asymov::roadmap {

inline constexpr double kOneDegree = 3.14159265358979323846 / 180.0;

class SteeringSpace {
 public:
  SteeringSpace(geometry::Steering steering, double turning_radius, double resolution,
                double max_yaw_step = kOneDegree);
  ~SteeringSpace();
  SteeringSpace(const SteeringSpace&) = delete;
  SteeringSpace& operator=(const SteeringSpace&) = delete;

  // Length of the steering curve from a to b (holonomic: translation + 0.5 * |yaw change|, OMPL's SE2
  // metric; car-like: Reeds–Shepp length in metres). A metric: symmetric, triangle inequality holds.
  double distance(const geometry::Pose2& a, const geometry::Pose2& b) const;
  // Appends the poses of the curve from a to b to `out`, a and b included, consecutive poses at most
  // resolution() apart in position and max_yaw_step apart in yaw. Thread safe.
  void interpolate(const geometry::Pose2& a, const geometry::Pose2& b,
                   std::vector<geometry::Pose2>& out) const;
  std::vector<geometry::Pose2> interpolate(const geometry::Pose2& a, const geometry::Pose2& b) const {
    std::vector<geometry::Pose2> out;
    interpolate(a, b, out);
    return out;
  }

  geometry::Steering steering() const { return steering_; }
  double turningRadius() const { return turning_radius_; }
  double resolution() const { return resolution_; }
  double maxYawStep() const { return max_yaw_step_; }
  const std::shared_ptr<ompl::base::StateSpace>& omplSpace() const { return space_; }

 private:
  geometry::Steering steering_;
  double turning_radius_;
  double resolution_;
  double max_yaw_step_;
  std::shared_ptr<ompl::base::StateSpace> space_;
};

}  // namespace asymov::roadmap
