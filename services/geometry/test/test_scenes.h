// Helpers building small scenes in code for the geometry tests.
#pragma once

#include "asymov/geometry/scene.h"

namespace asymov::geometry::testing {

inline Shape box(double sx, double sy, double sz, double x = 0, double y = 0, double z = -1,
                 std::string part = "", double yaw = 0) {
  Shape s;
  s.kind = Shape::Kind::kBox;
  s.size_x = sx;
  s.size_y = sy;
  s.size_z = sz;
  s.offset = Offset3{x, y, z < 0 ? sz / 2 : z, yaw};
  s.part = std::move(part);
  return s;
}

inline Shape cylinder(double radius, double height, double x = 0, double y = 0) {
  Shape s;
  s.kind = Shape::Kind::kCylinder;
  s.size_x = s.size_y = radius;
  s.size_z = height;
  s.offset = Offset3{x, y, height / 2, 0};
  return s;
}

inline Shape sphere(double radius, double x = 0, double y = 0, double z = -1) {
  Shape s;
  s.kind = Shape::Kind::kSphere;
  s.size_x = s.size_y = s.size_z = radius;
  s.offset = Offset3{x, y, z < 0 ? radius : z, 0};
  return s;
}

// A 1 m fork-lift: body 1.0 x 0.6 x 1.0 and forks 0.8 x 0.4 x 0.1 in front (x 0.5..1.3).
inline RobotModel forklift(std::string name, Pose2 initial = {}) {
  RobotModel r;
  r.name = std::move(name);
  r.initial = initial;
  r.shapes = {box(1.0, 0.6, 1.0, 0, 0, -1, "body"), box(0.8, 0.4, 0.1, 0.9, 0, -1, "forks")};
  return r;
}

inline ObjectModel crate(std::string name, Pose2 initial = {}, double size = 0.6) {
  ObjectModel o;
  o.name = std::move(name);
  o.initial = initial;
  o.shapes = {box(size, size, 0.5)};
  return o;
}

}  // namespace asymov::geometry::testing
