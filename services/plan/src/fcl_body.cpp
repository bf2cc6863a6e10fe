// FCL geometry for the validator, built directly from the plan file's shapes.
#include "fcl_body.h"

#include <fcl/geometry/octree/octree.h>
#include <octomap/octomap.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace asymov::plan::internal {

using geometry::Pose2;
using geometry::Shape;

namespace {

using Vec3 = fcl::Vector3d;

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Triangles of a binary or ASCII STL file.
Status readStl(const std::string& path, std::vector<Vec3>& vertices, std::vector<fcl::Triangle>& triangles) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return notFound(path + ": cannot open mesh file");
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto add = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    const auto base = vertices.size();
    vertices.push_back(a), vertices.push_back(b), vertices.push_back(c);
    triangles.emplace_back(base, base + 1, base + 2);
  };
  if (data.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, data.data() + 80, 4);
    if (data.size() == 84 + 50ull * count) {
      for (std::uint32_t i = 0; i < count; ++i) {
        float f[12];
        std::memcpy(f, data.data() + 84 + 50ull * i, sizeof f);
        add(Vec3(f[3], f[4], f[5]), Vec3(f[6], f[7], f[8]), Vec3(f[9], f[10], f[11]));
      }
      return Status::ok();
    }
  }
  std::istringstream text(data);
  std::string word;
  std::vector<Vec3> facet;
  while (text >> word) {
    if (word == "vertex") {
      double x, y, z;
      if (!(text >> x >> y >> z)) return invalidArgument(path + ": malformed 'vertex' line in ASCII STL");
      facet.emplace_back(x, y, z);
    } else if (word == "endfacet") {
      if (facet.size() != 3) return invalidArgument(path + ": STL facet without exactly 3 vertices");
      add(facet[0], facet[1], facet[2]);
      facet.clear();
    }
  }
  if (triangles.empty()) return invalidArgument(path + ": no triangles found (not an STL file?)");
  return Status::ok();
}

// Vertices and (fan-triangulated) faces of a Wavefront OBJ file.
Status readObj(const std::string& path, std::vector<Vec3>& vertices, std::vector<fcl::Triangle>& triangles) {
  std::ifstream in(path);
  if (!in) return notFound(path + ": cannot open mesh file");
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      double x, y, z;
      if (!(ls >> x >> y >> z))
        return invalidArgument(path + ":" + std::to_string(line_no) + ": malformed vertex");
      vertices.emplace_back(x, y, z);
    } else if (tag == "f") {
      std::vector<long> idx;
      std::string item;
      while (ls >> item) {
        long v = std::strtol(item.c_str(), nullptr, 10);
        if (v < 0) v = static_cast<long>(vertices.size()) + v + 1;
        if (v < 1 || v > static_cast<long>(vertices.size()))
          return invalidArgument(path + ":" + std::to_string(line_no) + ": face refers to a missing vertex");
        idx.push_back(v - 1);
      }
      if (idx.size() < 3)
        return invalidArgument(path + ":" + std::to_string(line_no) + ": face with < 3 vertices");
      for (std::size_t k = 2; k < idx.size(); ++k)
        triangles.emplace_back(static_cast<std::size_t>(idx[0]), static_cast<std::size_t>(idx[k - 1]),
                               static_cast<std::size_t>(idx[k]));
    }
  }
  if (triangles.empty()) return invalidArgument(path + ": no faces found");
  return Status::ok();
}

StatusOr<std::shared_ptr<fcl::CollisionGeometryd>> loadMesh(const std::string& path) {
  std::vector<Vec3> vertices;
  std::vector<fcl::Triangle> triangles;
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  Status st = ext == ".obj" ? readObj(path, vertices, triangles)
              : ext == ".stl"
                  ? readStl(path, vertices, triangles)
                  : Status(StatusCode::kUnimplemented, path + ": unsupported mesh format '" + ext +
                                                           "' (the validator reads STL and OBJ)");
  if (!st.isOk()) return st;
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  model->beginModel();
  model->addSubModel(vertices, triangles);
  model->endModel();
  return std::shared_ptr<fcl::CollisionGeometryd>(model);
}

// OctoMap file as FCL geometry; `bounds` receives the occupied cells' extent (min xyz, max xyz).
StatusOr<std::shared_ptr<fcl::CollisionGeometryd>> loadOctree(const std::string& path, double bounds[6]) {
  if (!std::filesystem::exists(path)) return notFound(path + ": cannot open OctoMap file");
  std::shared_ptr<octomap::OcTree> tree;
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  if (ext == ".bt") {
    tree = std::make_shared<octomap::OcTree>(0.05);
    if (!tree->readBinary(path)) return invalidArgument(path + ": not a readable binary OctoMap (.bt) file");
  } else {
    std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::read(path));
    auto* typed = dynamic_cast<octomap::OcTree*>(any.get());
    if (!typed) return invalidArgument(path + ": not a readable OcTree (.ot) file");
    any.release();
    tree.reset(typed);
  }
  tree->getMetricMin(bounds[0], bounds[1], bounds[2]);
  tree->getMetricMax(bounds[3], bounds[4], bounds[5]);
  return std::shared_ptr<fcl::CollisionGeometryd>(
      std::make_shared<fcl::OcTreed>(std::shared_ptr<const octomap::OcTree>(tree)));
}

}  // namespace

fcl::Transform3d shapeTransform(const Pose2& pose, const geometry::Offset3& offset) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() =
      Vec3(pose.x + c * offset.x - s * offset.y, pose.y + s * offset.x + c * offset.y, offset.z);
  tf.linear() = Eigen::AngleAxisd(pose.yaw + offset.yaw, Vec3::UnitZ()).toRotationMatrix();
  return tf;
}

StatusOr<FclShape> makeFclShape(const Shape& shape) {
  FclShape out;
  out.shape = shape;
  const auto& o = shape.offset;
  switch (shape.kind) {
    case Shape::Kind::kBox: {
      if (!(shape.size_x > 0 && shape.size_y > 0 && shape.size_z > 0))
        return invalidArgument("box with a non-positive size");
      out.geometry = std::make_shared<fcl::Boxd>(shape.size_x, shape.size_y, shape.size_z);
      const double hx = shape.size_x / 2, hy = shape.size_y / 2;
      out.corners = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
      out.zmin = o.z - shape.size_z / 2, out.zmax = o.z + shape.size_z / 2;
      break;
    }
    case Shape::Kind::kCylinder:
      if (!(shape.size_x > 0 && shape.size_z > 0))
        return invalidArgument("cylinder with a non-positive size");
      out.geometry = std::make_shared<fcl::Cylinderd>(shape.size_x, shape.size_z);
      out.zmin = o.z - shape.size_z / 2, out.zmax = o.z + shape.size_z / 2;
      break;
    case Shape::Kind::kSphere:
      if (!(shape.size_x > 0)) return invalidArgument("sphere with a non-positive radius");
      out.geometry = std::make_shared<fcl::Sphered>(shape.size_x);
      out.zmin = o.z - shape.size_x, out.zmax = o.z + shape.size_x;
      break;
    case Shape::Kind::kMesh:
    case Shape::Kind::kOcTree: {
      double b[6] = {0, 0, 0, 0, 0, 0};
      auto geom = shape.kind == Shape::Kind::kMesh ? loadMesh(shape.file) : loadOctree(shape.file, b);
      if (!geom.isOk()) return geom.status();
      out.geometry = *geom;
      if (shape.kind == Shape::Kind::kMesh) {
        out.geometry->computeLocalAABB();
        const auto& box = out.geometry->aabb_local;
        for (int k = 0; k < 3; ++k) b[k] = box.min_[k], b[k + 3] = box.max_[k];
      }
      out.corners = {{b[0], b[1]}, {b[3], b[1]}, {b[3], b[4]}, {b[0], b[4]}};
      out.zmin = o.z + b[2], out.zmax = o.z + b[5];
      break;
    }
  }
  // Bounding circle in the body frame.
  const double c = std::cos(o.yaw), s = std::sin(o.yaw);
  if (out.corners.empty()) {
    out.cx = o.x, out.cy = o.y, out.radius = shape.size_x;
  } else {
    double mx = 0, my = 0;
    for (auto [x, y] : out.corners) mx += x / 4, my += y / 4;
    out.cx = o.x + c * mx - s * my, out.cy = o.y + s * mx + c * my;
    for (auto [x, y] : out.corners) out.radius = std::max(out.radius, std::hypot(x - mx, y - my));
  }
  return out;
}

std::vector<std::pair<double, double>> footprintPolygon(const FclShape& s, const Pose2& pose) {
  std::vector<std::pair<double, double>> poly;
  const Pose2 frame = pose.compose({s.shape.offset.x, s.shape.offset.y, s.shape.offset.yaw});
  const double c = std::cos(frame.yaw), sn = std::sin(frame.yaw);
  for (auto [x, y] : s.corners) poly.emplace_back(frame.x + c * x - sn * y, frame.y + sn * x + c * y);
  return poly;
}

Rect footprintBounds(const FclShape& s, const Pose2& pose) {
  if (s.corners.empty()) {
    const Pose2 centre = pose.compose({s.shape.offset.x, s.shape.offset.y, 0.0});
    return {centre.x - s.radius, centre.x + s.radius, centre.y - s.radius, centre.y + s.radius};
  }
  Rect r{1e300, -1e300, 1e300, -1e300};
  for (auto [x, y] : footprintPolygon(s, pose)) {
    r.xmin = std::min(r.xmin, x), r.xmax = std::max(r.xmax, x);
    r.ymin = std::min(r.ymin, y), r.ymax = std::max(r.ymax, y);
  }
  return r;
}

bool shapesCollide(const FclShape& a, const Pose2& pa, const FclShape& b, const Pose2& pb) {
  if (a.zmax < b.zmin || b.zmax < a.zmin) return false;
  const double ca = std::cos(pa.yaw), sa = std::sin(pa.yaw), cb = std::cos(pb.yaw), sb = std::sin(pb.yaw);
  const double ax = pa.x + ca * a.cx - sa * a.cy, ay = pa.y + sa * a.cx + ca * a.cy;
  const double bx = pb.x + cb * b.cx - sb * b.cy, by = pb.y + sb * b.cx + cb * b.cy;
  const double reach = a.radius + b.radius + 1e-9;
  if ((ax - bx) * (ax - bx) + (ay - by) * (ay - by) > reach * reach) return false;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(a.geometry.get(), shapeTransform(pa, a.shape.offset), b.geometry.get(),
               shapeTransform(pb, b.shape.offset), request, result);
  return result.isCollision();
}

}  // namespace asymov::plan::internal
