// FCL geometry for asymov Shapes and planar poses: used by the FCL collision backend, the benchmarks
// and anyone who needs raw FCL objects for the same shapes.
#pragma once

#include <fcl/fcl.h>

#include <memory>

#include "asymov/core/status.h"
#include "asymov/geometry/pose2.h"
#include "asymov/geometry/shape.h"

namespace asymov::geometry {

// FCL geometry of a shape, in the shape's own frame (box/cylinder/sphere centred at the origin; meshes
// and OctoMaps in their file's frame). Reads mesh (STL/OBJ) and OctoMap (.bt/.ot) files; a file that
// cannot be read gives NOT_FOUND / INVALID_ARGUMENT.
StatusOr<std::shared_ptr<fcl::CollisionGeometryd>> makeFclGeometry(const Shape& shape);

// Rigid transform of an offset (translation + rotation about z).
fcl::Transform3d offsetTransform(const Offset3& offset);
// Rigid transform of a planar pose (z = 0).
fcl::Transform3d poseTransform(const Pose2& pose);

}  // namespace asymov::geometry
