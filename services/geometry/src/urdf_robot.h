// Collision geometry of a robot given as a URDF file (urdfdom), for a planar base: the collision
// elements of every link, placed through the kinematic tree with all joints at zero.
#pragma once

#include <string>
#include <vector>

#include "asymov/core/status.h"
#include "asymov/geometry/shape.h"

namespace asymov::geometry::internal {

// Shapes in the root link's frame, `part` = link name. Boxes may be rotated by any multiple of 90°
// about x/y (their sizes are permuted); cylinders must keep their axis vertical; meshes may only be
// rotated about z. Mesh file names may be relative to the URDF file or file:// URLs (package:// is
// refused: there is no ROS package path here). Errors name the URDF file and the link.
StatusOr<std::vector<Shape>> urdfCollisionShapes(const std::string& path);

}  // namespace asymov::geometry::internal
