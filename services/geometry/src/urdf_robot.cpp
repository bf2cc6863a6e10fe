// URDF collision geometry -> asymov Shapes (planar-base robots).
#include "urdf_robot.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#ifdef ASYMOV_HAVE_URDFDOM
#include <urdf_parser/urdf_parser.h>
#endif

namespace asymov::geometry::internal {
#ifdef ASYMOV_HAVE_URDFDOM
namespace {

constexpr double kTolerance = 1e-6;

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  double qx = 0, qy = 0, qz = 0, qw = 1;
  pose.rotation.getQuaternion(qx, qy, qz, qw);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
  t.translation() << pose.position.x, pose.position.y, pose.position.z;
  return t;
}

// Index of the local axis that `rotation` maps onto ±world z, or -1 if none does.
int verticalAxis(const Eigen::Matrix3d& rotation) {
  for (int axis = 0; axis < 3; ++axis) {
    if (std::fabs(std::fabs(rotation(2, axis)) - 1.0) < kTolerance) return axis;
  }
  return -1;
}

class Converter {
 public:
  explicit Converter(std::string path) : path_(std::move(path)) {
    directory_ = std::filesystem::path(path_).parent_path();
  }

  Status addLink(const urdf::Link& link, const Eigen::Isometry3d& link_pose, std::vector<Shape>& out) {
    for (const auto& collision : link.collision_array) {
      if (!collision || !collision->geometry) continue;
      const Eigen::Isometry3d pose = link_pose * toIsometry(collision->origin);
      auto shape = convert(link.name, *collision->geometry, pose);
      if (!shape.isOk()) return shape.status();
      out.push_back(*shape);
    }
    for (const auto& joint : link.child_joints) {
      const auto child = std::find_if(link.child_links.begin(), link.child_links.end(),
                                      [&](const auto& l) { return l && l->name == joint->child_link_name; });
      if (child == link.child_links.end()) continue;
      if (Status s = addLink(**child, link_pose * toIsometry(joint->parent_to_joint_origin_transform), out);
          !s.isOk()) {
        return s;
      }
    }
    return Status::ok();
  }

 private:
  Status error(const std::string& link, const std::string& message) const {
    return invalidArgument(path_ + ": link '" + link + "': " + message);
  }

  StatusOr<Shape> convert(const std::string& link, const urdf::Geometry& geometry,
                          const Eigen::Isometry3d& pose) const {
    Shape shape;
    shape.part = link;
    const Eigen::Matrix3d r = pose.rotation();
    shape.offset.x = pose.translation().x();
    shape.offset.y = pose.translation().y();
    shape.offset.z = pose.translation().z();
    const int vertical = verticalAxis(r);
    switch (geometry.type) {
      case urdf::Geometry::SPHERE: {
        const auto& sphere = static_cast<const urdf::Sphere&>(geometry);
        shape.kind = Shape::Kind::kSphere;
        shape.size_x = shape.size_y = shape.size_z = sphere.radius;
        if (!(sphere.radius > 0)) return error(link, "sphere radius must be > 0");
        return shape;
      }
      case urdf::Geometry::BOX: {
        const auto& box = static_cast<const urdf::Box&>(geometry);
        const double dims[3] = {box.dim.x, box.dim.y, box.dim.z};
        if (!(dims[0] > 0 && dims[1] > 0 && dims[2] > 0)) return error(link, "box sizes must be > 0");
        if (vertical < 0)
          return error(link, "box is tilted: only rotations keeping an axis vertical are supported");
        // The two horizontal local axes; the first gives the yaw.
        const int first = vertical == 0 ? 1 : 0, second = 3 - vertical - first;
        shape.kind = Shape::Kind::kBox;
        shape.size_x = dims[first];
        shape.size_y = dims[second];
        shape.size_z = dims[vertical];
        shape.offset.yaw = std::atan2(r(1, first), r(0, first));
        return shape;
      }
      case urdf::Geometry::CYLINDER: {
        const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
        if (!(cylinder.radius > 0 && cylinder.length > 0))
          return error(link, "cylinder radius and length must be > 0");
        if (vertical != 2)
          return error(link, "cylinder axis is not vertical (only vertical cylinders are supported)");
        shape.kind = Shape::Kind::kCylinder;
        shape.size_x = shape.size_y = cylinder.radius;
        shape.size_z = cylinder.length;
        return shape;
      }
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
        if (std::fabs(r(2, 2) - 1.0) > kTolerance) return error(link, "mesh may only be rotated about z");
        std::string file = mesh.filename;
        if (file.rfind("package://", 0) == 0) {
          return error(link, "mesh '" + file + "': package:// URLs cannot be resolved (use a relative path)");
        }
        if (file.rfind("file://", 0) == 0) file = file.substr(7);
        std::filesystem::path p(file);
        if (p.is_relative()) p = directory_ / p;
        if (!std::filesystem::exists(p)) return error(link, "mesh file '" + p.string() + "' not found");
        shape.kind = Shape::Kind::kMesh;
        shape.file = p.lexically_normal().string();
        shape.size_x = mesh.scale.x;
        shape.size_y = mesh.scale.y;
        shape.size_z = mesh.scale.z;
        shape.offset.yaw = std::atan2(r(1, 0), r(0, 0));
        return shape;
      }
    }
    return error(link, "unsupported collision geometry");
  }

  std::string path_;
  std::filesystem::path directory_;
};

}  // namespace

StatusOr<std::vector<Shape>> urdfCollisionShapes(const std::string& path) {
  std::ifstream in(path);
  if (!in) return notFound("URDF file '" + path + "' cannot be read");
  std::stringstream text;
  text << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  if (!model || !model->getRoot()) return invalidArgument(path + ": not a valid URDF robot");
  std::vector<Shape> shapes;
  Converter converter(path);
  if (Status s = converter.addLink(*model->getRoot(), Eigen::Isometry3d::Identity(), shapes); !s.isOk())
    return s;
  if (shapes.empty()) return invalidArgument(path + ": the URDF robot has no collision geometry");
  return shapes;
}

#else
StatusOr<std::vector<Shape>> urdfCollisionShapes(const std::string& path) {
  return Status(
      StatusCode::kUnimplemented,
      "cannot read URDF file '" + path + "': asymov was built without urdfdom (install liburdfdom-dev)");
}
#endif

}  // namespace asymov::geometry::internal
