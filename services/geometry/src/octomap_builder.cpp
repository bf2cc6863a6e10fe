// OctoMap of a scene's primitive obstacles from sampled surface points.
#include "asymov/geometry/octomap_builder.h"

#include <cmath>

#include "asymov/geometry/fcl_shapes.h"

namespace asymov::geometry {
namespace {

// Calls add(p) for points on the surface of `shape` (shape frame) spaced at most `step` apart.
template <typename Add>
void sampleSurface(const Shape& shape, double step, Add&& add) {
  auto count = [&](double length) { return std::max(1, static_cast<int>(std::ceil(length / step))); };
  switch (shape.kind) {
    case Shape::Kind::kBox: {
      const double h[3] = {shape.size_x / 2, shape.size_y / 2, shape.size_z / 2};
      for (int axis = 0; axis < 3; ++axis) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        const int nu = count(2 * h[u]), nv = count(2 * h[v]);
        for (double side : {-1.0, 1.0}) {
          for (int i = 0; i <= nu; ++i) {
            for (int j = 0; j <= nv; ++j) {
              double p[3];
              p[axis] = side * h[axis];
              p[u] = -h[u] + 2 * h[u] * i / nu;
              p[v] = -h[v] + 2 * h[v] * j / nv;
              add(p[0], p[1], p[2]);
            }
          }
        }
      }
      break;
    }
    case Shape::Kind::kCylinder: {
      const double r = shape.size_x, hz = shape.size_z / 2;
      const int na = count(2 * M_PI * r), nz = count(2 * hz), nr = count(r);
      for (int a = 0; a < na; ++a) {
        const double t = 2 * M_PI * a / na;
        for (int k = 0; k <= nz; ++k) add(r * std::cos(t), r * std::sin(t), -hz + 2 * hz * k / nz);
        for (int k = 0; k <= nr; ++k) {  // caps
          const double rr = r * k / nr;
          add(rr * std::cos(t), rr * std::sin(t), -hz);
          add(rr * std::cos(t), rr * std::sin(t), hz);
        }
      }
      break;
    }
    case Shape::Kind::kSphere: {
      const double r = shape.size_x;
      const int nl = count(M_PI * r);
      for (int i = 0; i <= nl; ++i) {
        const double phi = M_PI * i / nl, ring = r * std::sin(phi);
        const int na = count(2 * M_PI * ring);
        for (int a = 0; a < na; ++a) {
          const double t = 2 * M_PI * a / na;
          add(ring * std::cos(t), ring * std::sin(t), r * std::cos(phi));
        }
      }
      break;
    }
    case Shape::Kind::kMesh:
    case Shape::Kind::kOcTree:
      break;
  }
}

}  // namespace

StatusOr<std::shared_ptr<octomap::OcTree>> buildOctoMap(const Scene& scene, const OctoMapOptions& options) {
  if (!(options.resolution > 0)) return invalidArgument("OctoMap resolution must be > 0");
  auto tree = std::make_shared<octomap::OcTree>(options.resolution);
  const double step = options.resolution / 2;
  for (const auto& obstacle : scene.obstacles) {
    if (!obstacle.absent_when.empty() && !options.include_conditional) continue;
    for (const auto& shape : obstacle.shapes) {
      if (shape.kind == Shape::Kind::kMesh || shape.kind == Shape::Kind::kOcTree) {
        return invalidArgument("obstacle '" + obstacle.name +
                               "': only box, cylinder and sphere obstacles can be sampled");
      }
      const fcl::Transform3d tf = offsetTransform(shape.offset);
      sampleSurface(shape, step, [&](double x, double y, double z) {
        const fcl::Vector3d p = tf * fcl::Vector3d(x, y, z);
        tree->updateNode(
            octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())),
            true, /*lazy_eval=*/true);
      });
    }
  }
  tree->updateInnerOccupancy();
  return tree;
}

Status writeOctoMap(const octomap::OcTree& tree, const std::string& path) {
  const bool full = path.size() >= 3 && path.compare(path.size() - 3, 3, ".ot") == 0;
  const bool ok = full ? tree.write(path) : tree.writeBinaryConst(path);
  return ok ? Status::ok() : invalidArgument("cannot write OctoMap file '" + path + "'");
}

}  // namespace asymov::geometry
