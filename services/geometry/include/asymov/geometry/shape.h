// Shape: one collision primitive of a body (box, cylinder, sphere, mesh or OctoMap), placed in the body
// frame. Shared by the scene loader, the collision checker, the plan file and the validator.
#pragma once

#include <string>

namespace asymov::geometry {

// A rigid 3D offset restricted to what planar bodies need: translation and a rotation about z.
struct Offset3 {
  double x = 0.0, y = 0.0, z = 0.0, yaw = 0.0;
  bool operator==(const Offset3&) const = default;
};

struct Shape {
  enum class Kind { kBox, kCylinder, kSphere, kMesh, kOcTree };
  Kind kind = Kind::kBox;
  // Box: full extents; cylinder: size_x = radius, size_z = height (axis along z); sphere: size_x = radius;
  // mesh: per-axis scale factors of the file's vertices (0 = 1); OctoMap: unused.
  double size_x = 0.0, size_y = 0.0, size_z = 0.0;
  // Centre of the primitive (box/cylinder/sphere) or origin of the mesh/OctoMap, in the body frame.
  Offset3 offset;
  // Mesh (STL/OBJ) or OctoMap (.bt/.ot) file, absolute path; empty for primitives.
  std::string file;
  // The part of the body this shape belongs to ("body", "mast", "forks"...): grasps name the parts
  // that may overlap the grasped object.
  std::string part;
  bool operator==(const Shape&) const = default;
};

}  // namespace asymov::geometry
