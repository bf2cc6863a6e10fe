// The validator's own FCL model of plan shapes (independent of asymov::geometry's CollisionWorld):
// FCL geometry per shape, cheap bounding prechecks, footprints and world transforms.
#pragma once

#include <fcl/fcl.h>

#include <memory>
#include <string>
#include <vector>

#include "asymov/core/status.h"
#include "asymov/geometry/pose2.h"
#include "asymov/geometry/shape.h"

namespace asymov::plan::internal {

struct Rect {
  double xmin, xmax, ymin, ymax;
};

// One shape ready for collision queries.
struct FclShape {
  geometry::Shape shape;
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  // Bounding circle in the body frame (centre, radius) and z extent: used to skip far pairs.
  double cx = 0.0, cy = 0.0, radius = 0.0, zmin = 0.0, zmax = 0.0;
  // Corners of the xy footprint in the shape frame (box: 4 corners; mesh/OctoMap: AABB corners);
  // empty for round shapes (cylinder, sphere: circle of `radius` around the shape origin).
  std::vector<std::pair<double, double>> corners;
};

// Builds the FCL geometry of a shape. Mesh files: binary/ASCII STL and OBJ; OctoMap: .bt and .ot.
StatusOr<FclShape> makeFclShape(const geometry::Shape& shape);

// World transform of a shape of a body at `pose` (pose ∘ shape offset, z from the offset).
fcl::Transform3d shapeTransform(const geometry::Pose2& pose, const geometry::Offset3& offset);

// Axis-aligned bounding rectangle of the shape's xy footprint with the body at `pose` (exact for boxes
// and round shapes).
Rect footprintBounds(const FclShape& s, const geometry::Pose2& pose);

// Footprint polygon (world xy) of a box/mesh/OctoMap shape; empty for round shapes.
std::vector<std::pair<double, double>> footprintPolygon(const FclShape& s, const geometry::Pose2& pose);

// Do the two shapes (their bodies at pa and pb) collide? Touching counts as contact (FCL's rule).
bool shapesCollide(const FclShape& a, const geometry::Pose2& pa, const FclShape& b,
                   const geometry::Pose2& pb);

}  // namespace asymov::plan::internal
