// FCL geometry for asymov Shapes: primitives, OctoMap files (fcl::OcTreed) and triangle meshes.
#include "asymov/geometry/fcl_shapes.h"

#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "asymov/geometry/scene_limits.h"
#include "mesh_reader.h"

namespace asymov::geometry {
namespace {

bool endsWith(const std::string& s, std::string_view suffix) {
  if (s.size() < suffix.size()) return false;
  for (std::size_t i = 0; i < suffix.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(s[s.size() - suffix.size() + i])) != suffix[i]) return false;
  }
  return true;
}

StatusOr<std::shared_ptr<fcl::CollisionGeometryd>> loadOcTree(const std::string& file) {
  if (!std::filesystem::exists(file)) return notFound("OctoMap file '" + file + "' does not exist");
  std::shared_ptr<octomap::OcTree> tree;
  if (endsWith(file, ".bt")) {
    tree = std::make_shared<octomap::OcTree>(0.1);
    if (!tree->readBinary(file)) return invalidArgument("cannot read OctoMap binary file '" + file + "'");
  } else if (endsWith(file, ".ot")) {
    std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::read(file));
    auto* as_tree = dynamic_cast<octomap::OcTree*>(any.get());
    if (as_tree == nullptr) return invalidArgument("'" + file + "' is not an OcTree (.ot) file");
    any.release();
    tree.reset(as_tree);
  } else {
    return invalidArgument("OctoMap file '" + file + "' must end in .bt or .ot");
  }
  std::shared_ptr<const octomap::OcTree> const_tree = tree;
  auto geometry = std::make_shared<fcl::OcTreed>(const_tree);
  return std::shared_ptr<fcl::CollisionGeometryd>(geometry);
}

StatusOr<std::shared_ptr<fcl::CollisionGeometryd>> loadMesh(const Shape& shape) {
  auto mesh = internal::readMesh(shape.file);
  if (!mesh.isOk()) return mesh.status();
  // Mesh sizes are per-axis scale factors (0 = 1).
  const double sx = shape.size_x > 0.0 ? shape.size_x : 1.0, sy = shape.size_y > 0.0 ? shape.size_y : 1.0,
               sz = shape.size_z > 0.0 ? shape.size_z : 1.0;
  std::vector<fcl::Vector3d> points;
  points.reserve(mesh->vertices.size());
  for (const auto& v : mesh->vertices) points.emplace_back(v[0] * sx, v[1] * sy, v[2] * sz);
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh->triangles.size());
  for (const auto& t : mesh->triangles) triangles.emplace_back(t[0], t[1], t[2]);
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  model->addSubModel(points, triangles);
  model->endModel();
  model->computeLocalAABB();
  return std::shared_ptr<fcl::CollisionGeometryd>(model);
}

}  // namespace

StatusOr<std::shared_ptr<fcl::CollisionGeometryd>> makeFclGeometry(const Shape& shape) {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  switch (shape.kind) {
    case Shape::Kind::kBox:
      if (!(shape.size_x > 0 && shape.size_y > 0 && shape.size_z > 0))
        return invalidArgument("box sizes must be > 0");
      geometry = std::make_shared<fcl::Boxd>(shape.size_x, shape.size_y, shape.size_z);
      break;
    case Shape::Kind::kCylinder:
      if (!(shape.size_x > 0 && shape.size_z > 0))
        return invalidArgument("cylinder radius and height must be > 0");
      geometry = std::make_shared<fcl::Cylinderd>(shape.size_x, shape.size_z);
      break;
    case Shape::Kind::kSphere:
      if (!(shape.size_x > 0)) return invalidArgument("sphere radius must be > 0");
      geometry = std::make_shared<fcl::Sphered>(shape.size_x);
      break;
    case Shape::Kind::kOcTree: {
      auto tree = loadOcTree(shape.file);
      if (!tree.isOk()) return tree.status();
      geometry = *tree;
      break;
    }
    case Shape::Kind::kMesh: {
      auto mesh = loadMesh(shape);
      if (!mesh.isOk()) return mesh.status();
      geometry = *mesh;
      break;
    }
  }
  geometry->computeLocalAABB();
  // Meshes, octrees and URDF links do not pass the YAML reader's number check: every shape is held
  // to the scene format's extent here, before FCL squares anything (1e154 overflows).
  const auto& box = geometry->aabb_local;
  for (int k = 0; k < 3; ++k) {
    if (!(std::fabs(box.min_[k]) <= kMaxSceneMagnitude && std::fabs(box.max_[k]) <= kMaxSceneMagnitude))
      return invalidArgument(
          "the shape extends beyond ±1e6 m of its reference point (the scene format's limit)");
  }
  return geometry;
}

fcl::Transform3d offsetTransform(const Offset3& offset) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  const double c = std::cos(offset.yaw), s = std::sin(offset.yaw);
  t.linear() << c, -s, 0, s, c, 0, 0, 0, 1;
  t.translation() << offset.x, offset.y, offset.z;
  return t;
}

fcl::Transform3d poseTransform(const Pose2& pose) {
  return offsetTransform(Offset3{pose.x, pose.y, 0.0, pose.yaw});
}

}  // namespace asymov::geometry
