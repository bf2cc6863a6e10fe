// Scene: the world model of a task-and-motion problem (aSyMov §2.1) — workspace bounds, static and
// conditional obstacles, planar robots, movable objects, grasps, named regions and configurations.
#pragma once

#include <cmath>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "asymov/geometry/pose2.h"
#include "asymov/geometry/shape.h"

namespace asymov::geometry {

// Workspace bounds of the planar base positions.
struct Bounds2 {
  double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;
  bool contains(double x, double y) const { return x >= xmin && x <= xmax && y >= ymin && y <= ymax; }
  double diagonal() const { return std::hypot(xmax - xmin, ymax - ymin); }
  bool operator==(const Bounds2&) const = default;
};

// An axis-aligned named area of the floor (goal area, door area, key station...).
struct Region {
  std::string name;
  double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;
  bool contains(double x, double y) const { return x >= xmin && x <= xmax && y >= ymin && y <= ymax; }
  bool operator==(const Region&) const = default;
};

enum class Steering { kHolonomic, kReedsShepp };

// A robot with a planar base (x, y, yaw); shapes are in the base frame, `part` names their role.
struct RobotModel {
  std::string name;
  std::vector<Shape> shapes;
  Steering steering = Steering::kHolonomic;
  double turning_radius = 0.0;  // Reeds–Shepp only (m)
  double max_speed = 1.0;       // m/s
  double max_yaw_rate = 1.0;    // rad/s
  Pose2 initial;
};

// A movable object resting on the floor; shapes in the object frame.
struct ObjectModel {
  std::string name;
  std::vector<Shape> shapes;
  Pose2 initial;
  std::vector<std::string> placement_regions;  // empty = anywhere on the floor
};

// How robot `robot` holds object `object`: the object's pose in the robot frame.
struct GraspModel {
  std::string robot, object;
  Pose2 object_in_robot;
  bool both_ends = false;                  // the object may also be held at yaw + pi
  std::vector<std::string> overlap_parts;  // robot parts that may overlap the object ("forks")
};

// A static obstacle, shapes in the world frame. A conditional obstacle (absent_when non-empty) exists
// only while the symbolic fact is false (a closed door).
struct ObstacleModel {
  std::string name;
  std::vector<Shape> shapes;
  std::string absent_when;  // e.g. "(door-open d1)"; empty = always present
};

struct Scene {
  std::string file;  // the YAML file it was loaded from (empty when built in code)
  Bounds2 bounds;
  std::vector<ObstacleModel> obstacles;
  std::vector<RobotModel> robots;
  std::vector<ObjectModel> objects;
  std::vector<GraspModel> grasps;
  std::vector<Region> regions;
  std::map<std::string, Pose2> named_configurations;
  // Files the loader read besides the YAML that shapes do not name (URDF files), absolute.
  std::vector<std::string> urdf_files;

  // nullptr when unknown.
  const RobotModel* robot(std::string_view name) const;
  const ObjectModel* object(std::string_view name) const;
  const ObstacleModel* obstacle(std::string_view name) const;
  const Region* region(std::string_view name) const;
  const GraspModel* grasp(std::string_view robot, std::string_view object) const;
  const Pose2* namedConfiguration(std::string_view name) const;
};

}  // namespace asymov::geometry
