// FCL backend of CollisionWorld: broadphase against the static environment, shape-pair narrow phase
// between bodies (with xy bounding-circle and AABB rejection first), distances through fcl::distance.
#include "fcl_collision_world.h"

#include <fcl/geometry/octree/octree.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <unordered_set>

#include "asymov/geometry/fcl_shapes.h"

namespace asymov::geometry::internal {
namespace {

std::atomic<std::uint64_t> next_world_uid{1};

bool paddable(const Shape& shape) {
  return shape.kind == Shape::Kind::kBox || shape.kind == Shape::Kind::kCylinder ||
         shape.kind == Shape::Kind::kSphere;
}

// The shape grown by CollisionWorld::kContactPadding in x and y (see there).
Shape padded(Shape shape) {
  switch (shape.kind) {
    case Shape::Kind::kBox:
      shape.size_x += 2 * CollisionWorld::kContactPadding;
      shape.size_y += 2 * CollisionWorld::kContactPadding;
      break;
    case Shape::Kind::kCylinder:
    case Shape::Kind::kSphere:
      shape.size_x += CollisionWorld::kContactPadding;
      break;
    default:
      break;  // meshes and OctoMaps as they are
  }
  return shape;
}

bool finite(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

struct CollideData {
  bool collided = false;
  std::uint64_t checks = 0;
  // When set, record every static obstacle hit instead of stopping at the first one.
  std::vector<std::size_t>* hits = nullptr;
};

bool collideCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata) {
  auto* data = static_cast<CollideData*>(cdata);
  if (data->collided && data->hits == nullptr) return true;
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  ++data->checks;
  if (fcl::collide(o1, o2, request, result) > 0) {
    data->collided = true;
    if (data->hits != nullptr) {
      // The static object carries its owner index as user data; the query object carries none.
      void* owner = o1->getUserData() != nullptr ? o1->getUserData() : o2->getUserData();
      if (owner != nullptr) data->hits->push_back(reinterpret_cast<std::size_t>(owner) - 1);
    }
  }
  return data->collided && data->hits == nullptr;
}

struct DistanceData {
  double min_distance = std::numeric_limits<double>::max();
  std::uint64_t checks = 0;
};

bool distanceCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata, double& dist) {
  auto* data = static_cast<DistanceData*>(cdata);
  fcl::DistanceRequestd request;
  // FCL's own GJK: ~3x faster than libccd's on box pairs (the roadmap's clearance march calls this
  // on its hot path); both are approximate, and the callers keep a margin.
  request.gjk_solver_type = fcl::GST_INDEP;
  fcl::DistanceResultd result;
  ++data->checks;
  fcl::distance(o1, o2, request, result);
  data->min_distance = std::min(data->min_distance, std::max(0.0, result.min_distance));
  dist = data->min_distance;
  return data->min_distance <= 0.0;
}

// The occupied leaves of an OcTree (FCL's occupancy test, as its collision queries use) as boxes
// {cx, cy, cz, sx, sy, sz}: leaves are split into voxels of the finest leaf size, then merged greedily
// along x, then y, then z (the union is exactly the occupied space).
std::vector<std::array<double, 6>> mergedOccupiedBoxes(const fcl::OcTreed& tree) {
  const auto leaves = tree.toBoxes();  // {x, y, z, size, occupancy, threshold}
  std::vector<std::array<double, 6>> out;
  if (leaves.empty()) return out;
  double res = leaves.front()[3];
  double ox = leaves.front()[0], oy = leaves.front()[1], oz = leaves.front()[2];
  for (const auto& l : leaves) {
    res = std::min(res, l[3]);
    ox = std::min(ox, l[0] - l[3] / 2);
    oy = std::min(oy, l[1] - l[3] / 2);
    oz = std::min(oz, l[2] - l[3] / 2);
  }
  using Key = std::uint64_t;
  constexpr int kBits = 21;
  auto key = [](long x, long y, long z) {
    return (static_cast<Key>(z) << (2 * kBits)) | (static_cast<Key>(y) << kBits) | static_cast<Key>(x);
  };
  std::unordered_set<Key> voxels;
  for (const auto& l : leaves) {
    const long n = std::max(1L, std::lround(l[3] / res));
    const long x0 = std::lround((l[0] - l[3] / 2 - ox) / res), y0 = std::lround((l[1] - l[3] / 2 - oy) / res),
               z0 = std::lround((l[2] - l[3] / 2 - oz) / res);
    for (long i = 0; i < n; ++i)
      for (long j = 0; j < n; ++j)
        for (long k = 0; k < n; ++k) voxels.insert(key(x0 + i, y0 + j, z0 + k));
  }
  std::vector<Key> order(voxels.begin(), voxels.end());
  std::sort(order.begin(), order.end());  // by z, then y, then x
  std::unordered_set<Key> used;
  auto free = [&](long x, long y, long z) {
    const Key k = key(x, y, z);
    return voxels.count(k) != 0 && used.count(k) == 0;
  };
  const Key mask = (Key{1} << kBits) - 1;
  for (Key k : order) {
    if (used.count(k)) continue;
    const long x = static_cast<long>(k & mask), y = static_cast<long>((k >> kBits) & mask),
               z = static_cast<long>(k >> (2 * kBits));
    long x1 = x, y1 = y, z1 = z;
    while (free(x1 + 1, y, z)) ++x1;
    auto rowFree = [&](long yy, long zz) {
      for (long xx = x; xx <= x1; ++xx)
        if (!free(xx, yy, zz)) return false;
      return true;
    };
    while (rowFree(y1 + 1, z)) ++y1;
    auto layerFree = [&](long zz) {
      for (long yy = y; yy <= y1; ++yy)
        if (!rowFree(yy, zz)) return false;
      return true;
    };
    while (layerFree(z1 + 1)) ++z1;
    for (long zz = z; zz <= z1; ++zz)
      for (long yy = y; yy <= y1; ++yy)
        for (long xx = x; xx <= x1; ++xx) used.insert(key(xx, yy, zz));
    out.push_back({ox + res * (x + x1 + 1) / 2.0, oy + res * (y + y1 + 1) / 2.0,
                   oz + res * (z + z1 + 1) / 2.0, res * static_cast<double>(x1 - x + 1),
                   res * static_cast<double>(y1 - y + 1), res * static_cast<double>(z1 - z + 1)});
  }
  return out;
}

}  // namespace

// Per-thread query objects: one CollisionObject per shape of every body, sharing the world's geometry.
struct FclCollisionWorld::Scratch {
  std::uint64_t uid = 0;
  std::vector<std::vector<std::unique_ptr<fcl::CollisionObjectd>>> objects;
};

StatusOr<std::shared_ptr<const CollisionWorld>> FclCollisionWorld::build(const Scene& scene) {
  std::shared_ptr<FclCollisionWorld> world(new FclCollisionWorld());
  world->uid_ = next_world_uid.fetch_add(1);
  if (Status s = world->buildBodies(scene); !s.isOk()) return s;

  // Static environment.
  world->static_manager_ = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
  std::size_t owner = 0;
  std::vector<fcl::CollisionObjectd*> registered;
  bool all_boxes = true;
  auto addPrism = [&](const Prism& p) {
    world->static_prisms_.push_back({p, p.xmin(), p.xmax(), p.ymin(), p.ymax()});
  };
  for (const auto& o : scene.obstacles) {
    if (!o.absent_when.empty()) continue;
    for (const auto& shape : o.shapes) {
      auto geometry = makeFclGeometry(shape);
      if (!geometry.isOk())
        return invalidArgument("obstacle '" + o.name + "': " + geometry.status().message());
      auto add = [&](std::shared_ptr<fcl::CollisionGeometryd> g, const fcl::Transform3d& tf) {
        auto object = std::make_unique<fcl::CollisionObjectd>(std::move(g), tf);
        object->computeAABB();
        object->setUserData(reinterpret_cast<void*>(owner + 1));
        registered.push_back(object.get());
        world->static_objects_.push_back(std::move(object));
        world->static_owner_.push_back(owner);
      };
      if (const auto* tree = dynamic_cast<const fcl::OcTreed*>(geometry->get())) {
        // A static OctoMap as the exact union of its occupied voxels, merged into few boxes: FCL's
        // octree traversal per query is the hot path otherwise (~20x slower on B7), and boxes also
        // give cheap clearance queries.
        for (const auto& b : mergedOccupiedBoxes(*tree)) {
          fcl::Transform3d local = fcl::Transform3d::Identity();
          local.translation() = fcl::Vector3d(b[0], b[1], b[2]);
          add(std::make_shared<fcl::Boxd>(b[3], b[4], b[5]), offsetTransform(shape.offset) * local);
          addPrism(placePrism(shape.offset.x, shape.offset.y, shape.offset.yaw, b[0], b[1],
                              shape.offset.z + b[2], 0.0, b[3] / 2, b[4] / 2, b[5] / 2));
        }
        continue;
      }
      add(*geometry, offsetTransform(shape.offset));
      if (shape.kind == Shape::Kind::kBox) {
        addPrism(placePrism(0, 0, 0, shape.offset.x, shape.offset.y, shape.offset.z, shape.offset.yaw,
                            shape.size_x / 2, shape.size_y / 2, shape.size_z / 2));
      } else {
        all_boxes = false;
      }
    }
    ++owner;
  }
  world->static_manager_->registerObjects(registered);
  world->static_manager_->setup();
  world->exact_clearance_ = all_boxes && world->static_prisms_.size() <= kMaxExactClearanceBoxes;
  if (!world->exact_clearance_) world->static_prisms_.clear();

  // Body geometry.
  std::vector<std::vector<std::shared_ptr<fcl::CollisionGeometryd>>> base_geometry(world->bodies_.size());
  for (std::size_t i = 0; i < world->bodies_.size(); ++i) {
    const auto& info = world->bodies_[i];
    BodyGeometry body;
    body.zmin = std::numeric_limits<double>::max();
    body.zmax = std::numeric_limits<double>::lowest();
    body.all_boxes = !info.shapes.empty();
    for (std::size_t k = 0; k < info.shapes.size(); ++k) {
      const Shape& shape = info.shapes[k];
      ShapeGeometry sg;
      // Composed bodies reuse the geometry of their parts (files are read once).
      if (info.kind == BodyKind::kComposed) {
        const auto& robot_shapes = world->bodies_[static_cast<std::size_t>(info.robot)].shapes;
        sg.geometry = k < robot_shapes.size()
                          ? base_geometry[static_cast<std::size_t>(info.robot)][k]
                          : base_geometry[static_cast<std::size_t>(info.object)][k - robot_shapes.size()];
        sg.robot = k < robot_shapes.size() ? info.robot : kNoBody;
      } else {
        auto geometry = makeFclGeometry(info.kind == BodyKind::kObstacle ? shape : padded(shape));
        if (!geometry.isOk())
          return invalidArgument("body '" + info.name + "': " + geometry.status().message());
        sg.geometry = *geometry;
        sg.robot = info.kind == BodyKind::kRobot ? static_cast<BodyId>(i) : kNoBody;
      }
      base_geometry[i].push_back(sg.geometry);
      sg.local = offsetTransform(shape.offset);
      // Body-frame AABB of the shape's local AABB (rotated about z).
      const auto& aabb = sg.geometry->aabb_local;
      const fcl::Vector3d centre = sg.local * aabb.center();
      const double lx = aabb.width() / 2, ly = aabb.height() / 2;
      const double c = std::fabs(std::cos(shape.offset.yaw)), s = std::fabs(std::sin(shape.offset.yaw));
      sg.cx = centre.x();
      sg.cy = centre.y();
      sg.hx = c * lx + s * ly;
      sg.hy = s * lx + c * ly;
      const double pad = info.kind != BodyKind::kObstacle && paddable(shape) ? kContactPadding : 0.0;
      if (shape.kind == Shape::Kind::kBox) {
        sg.box = true;
        sg.ox = shape.offset.x, sg.oy = shape.offset.y, sg.oz = shape.offset.z;
        sg.ocos = std::cos(shape.offset.yaw), sg.osin = std::sin(shape.offset.yaw);
        sg.lx = shape.size_x / 2 + pad, sg.ly = shape.size_y / 2 + pad, sg.lz = shape.size_z / 2;
      } else {
        body.all_boxes = false;
      }
      sg.bx = c * (lx - pad) + s * (ly - pad);
      sg.by = s * (lx - pad) + c * (ly - pad);
      sg.zmin = centre.z() - aabb.depth() / 2;
      sg.zmax = centre.z() + aabb.depth() / 2;
      body.radius = std::max(body.radius, std::hypot(std::fabs(sg.cx) + sg.hx, std::fabs(sg.cy) + sg.hy));
      body.zmin = std::min(body.zmin, sg.zmin);
      body.zmax = std::max(body.zmax, sg.zmax);
      body.shapes.push_back(std::move(sg));
    }
    world->geometries_.push_back(std::move(body));
  }
  // Grasp overlap permissions: a robot shape whose part is an overlap part of grasp (robot, object).
  for (const auto& g : scene.grasps) {
    const BodyId robot = world->robotBody(g.robot), object = world->objectBody(g.object);
    for (std::size_t i = 0; i < world->bodies_.size(); ++i) {
      auto& body = world->geometries_[i];
      for (std::size_t k = 0; k < body.shapes.size(); ++k) {
        auto& sg = body.shapes[k];
        const auto& part = world->bodies_[i].shapes[k].part;
        if (sg.robot == robot &&
            std::find(g.overlap_parts.begin(), g.overlap_parts.end(), part) != g.overlap_parts.end()) {
          sg.may_overlap.push_back(object);
        }
      }
    }
  }
  return std::shared_ptr<const CollisionWorld>(std::move(world));
}

FclCollisionWorld::Scratch& FclCollisionWorld::scratch() const {
  thread_local std::vector<std::unique_ptr<Scratch>> cache;
  for (auto& s : cache) {
    if (s->uid == uid_) return *s;
  }
  if (cache.size() >= 8) cache.erase(cache.begin());
  auto s = std::make_unique<Scratch>();
  s->uid = uid_;
  s->objects.resize(geometries_.size());
  for (std::size_t i = 0; i < geometries_.size(); ++i) {
    for (const auto& sg : geometries_[i].shapes)
      s->objects[i].push_back(std::make_unique<fcl::CollisionObjectd>(sg.geometry));
  }
  cache.push_back(std::move(s));
  return *cache.back();
}

FclCollisionWorld::WorldBox FclCollisionWorld::worldBox(const ShapeGeometry& s, double c, double sn,
                                                        const Pose2& pose, bool padded) {
  const double x = pose.x + c * s.cx - sn * s.cy, y = pose.y + sn * s.cx + c * s.cy;
  const double ac = std::fabs(c), as = std::fabs(sn);
  const double sx = padded ? s.hx : s.bx, sy = padded ? s.hy : s.by;
  const double hx = ac * sx + as * sy, hy = as * sx + ac * sy;
  return {x - hx, x + hx, y - hy, y + hy, s.zmin, s.zmax};
}

bool FclCollisionWorld::insideBounds(BodyId body, const Pose2& pose) const {
  if (!validId(body) || !finite(pose)) return false;
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  for (const auto& sg : geometries_[static_cast<std::size_t>(body)].shapes) {
    // The shape itself must be inside (its contact padding may stick out: the bounds are no body).
    const WorldBox b = worldBox(sg, c, s, pose, /*padded=*/false);
    if (b.xmin < bounds_.xmin || b.xmax > bounds_.xmax || b.ymin < bounds_.ymin || b.ymax > bounds_.ymax)
      return false;
  }
  return true;
}

bool FclCollisionWorld::staticQuery(BodyId body, const Pose2& pose, std::vector<std::string>* names) const {
  if (static_objects_.empty()) return false;
  auto& objects = scratch().objects[static_cast<std::size_t>(body)];
  const auto& shapes = geometries_[static_cast<std::size_t>(body)].shapes;
  const fcl::Transform3d base = poseTransform(pose);
  CollideData data;
  std::vector<std::size_t> hits;
  if (names != nullptr) data.hits = &hits;
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    auto& object = *objects[k];
    object.setTransform(base * shapes[k].local);
    object.computeAABB();
    static_manager_->collide(&object, &data, collideCallback);
    if (data.collided && names == nullptr) break;
  }
  addChecks(data.checks);
  if (names != nullptr) {
    std::sort(hits.begin(), hits.end());
    hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
    for (std::size_t h : hits) names->push_back(static_obstacle_names_[h]);
  }
  return data.collided;
}

bool FclCollisionWorld::isStaticValid(BodyId body, const Pose2& pose) const {
  if (!insideBounds(body, pose)) return false;
  const auto& geometry = geometries_[static_cast<std::size_t>(body)];
  if (exact_clearance_ && geometry.all_boxes) return !exactStaticCollides(geometry, pose);
  return !staticQuery(body, pose, nullptr);
}

std::vector<std::string> FclCollisionWorld::staticCollisions(BodyId body, const Pose2& pose) const {
  std::vector<std::string> names;
  if (validId(body) && finite(pose)) staticQuery(body, pose, &names);
  return names;
}

bool FclCollisionWorld::collide(BodyId a, const Pose2& pa, BodyId b, const Pose2& pb,
                                bool allow_grasp_overlap) const {
  if (!validId(a) || !validId(b)) return false;
  if (!finite(pa) || !finite(pb)) return true;  // never call a non-finite pose free
  const auto& ga = geometries_[static_cast<std::size_t>(a)];
  const auto& gb = geometries_[static_cast<std::size_t>(b)];
  if (geometry::distance(pa, pb) > ga.radius + gb.radius) return false;
  if (ga.zmax < gb.zmin || gb.zmax < ga.zmin) return false;
  const double ca = std::cos(pa.yaw), sa = std::sin(pa.yaw), cb = std::cos(pb.yaw), sb = std::sin(pb.yaw);
  std::optional<fcl::Transform3d> ta, tb;  // for the FCL queries of non-box shapes
  const BodyKind kind_a = bodyKind(a), kind_b = bodyKind(b);
  std::uint64_t checks = 0;
  bool collided = false;
  for (const auto& sa_geom : ga.shapes) {
    const bool a_may =
        allow_grasp_overlap && kind_b == BodyKind::kObject &&
        std::find(sa_geom.may_overlap.begin(), sa_geom.may_overlap.end(), b) != sa_geom.may_overlap.end();
    if (a_may) continue;
    const WorldBox box_a = worldBox(sa_geom, ca, sa, pa);
    for (const auto& sb_geom : gb.shapes) {
      const bool b_may =
          allow_grasp_overlap && kind_a == BodyKind::kObject &&
          std::find(sb_geom.may_overlap.begin(), sb_geom.may_overlap.end(), a) != sb_geom.may_overlap.end();
      if (b_may) continue;
      const WorldBox box_b = worldBox(sb_geom, cb, sb, pb);
      if (box_a.xmax < box_b.xmin || box_b.xmax < box_a.xmin || box_a.ymax < box_b.ymin ||
          box_b.ymax < box_a.ymin || box_a.zmax < box_b.zmin || box_b.zmax < box_a.zmin) {
        continue;
      }
      ++checks;
      if (sa_geom.box && sb_geom.box) {  // exact, without FCL (prism_distance.h)
        if (prismsIntersect(worldPrism(sa_geom, pa, ca, sa), worldPrism(sb_geom, pb, cb, sb))) {
          collided = true;
          break;
        }
        continue;
      }
      if (!ta) ta = poseTransform(pa), tb = poseTransform(pb);
      fcl::CollisionRequestd request;
      fcl::CollisionResultd result;
      if (fcl::collide(sa_geom.geometry.get(), *ta * sa_geom.local, sb_geom.geometry.get(),
                       *tb * sb_geom.local, request, result) > 0) {
        collided = true;
        break;
      }
    }
    if (collided) break;
  }
  addChecks(checks);
  return collided;
}

Prism FclCollisionWorld::worldPrism(const ShapeGeometry& s, const Pose2& pose, double c, double sn) {
  return placePrism(pose.x, pose.y, c, sn, s.ox, s.oy, s.oz, s.ocos, s.osin, s.lx, s.ly, s.lz);
}

double FclCollisionWorld::exactStaticClearance(const BodyGeometry& body, const Pose2& pose) const {
  double best = std::numeric_limits<double>::max();
  std::uint64_t checks = 0;
  const double pc = std::cos(pose.yaw), ps = std::sin(pose.yaw);
  for (const auto& sg : body.shapes) {
    const Prism q = worldPrism(sg, pose, pc, ps);
    const double qx0 = q.xmin(), qx1 = q.xmax(), qy0 = q.ymin(), qy1 = q.ymax();
    for (const auto& p : static_prisms_) {
      // Lower bound from the xy bounds and the z intervals first (most boxes are far).
      const double dx = std::max({0.0, qx0 - p.xmax, p.xmin - qx1});
      const double dy = std::max({0.0, qy0 - p.ymax, p.ymin - qy1});
      const double dz = std::max({0.0, q.zmin - p.prism.zmax, p.prism.zmin - q.zmax});
      if (dx * dx + dy * dy + dz * dz >= best * best) continue;
      ++checks;
      best = std::min(best, prismDistance(q, p.prism));
      if (best <= 0.0) {
        addChecks(checks);
        return 0.0;
      }
    }
  }
  addChecks(checks);
  return best;
}

bool FclCollisionWorld::exactStaticCollides(const BodyGeometry& body, const Pose2& pose) const {
  std::uint64_t checks = 0;
  const double pc = std::cos(pose.yaw), ps = std::sin(pose.yaw);
  bool hit = false;
  for (const auto& sg : body.shapes) {
    const Prism q = worldPrism(sg, pose, pc, ps);
    const double qx0 = q.xmin(), qx1 = q.xmax(), qy0 = q.ymin(), qy1 = q.ymax();
    for (const auto& p : static_prisms_) {
      if (qx1 < p.xmin || p.xmax < qx0 || qy1 < p.ymin || p.ymax < qy0 || q.zmax < p.prism.zmin ||
          p.prism.zmax < q.zmin)
        continue;
      ++checks;
      if (prismsIntersect(q, p.prism)) {
        hit = true;
        break;
      }
    }
    if (hit) break;
  }
  addChecks(checks);
  return hit;
}

double FclCollisionWorld::staticClearance(BodyId body, const Pose2& pose) const {
  if (!validId(body) || static_objects_.empty()) return std::numeric_limits<double>::max();
  if (!finite(pose)) return 0.0;
  const auto& geometry = geometries_[static_cast<std::size_t>(body)];
  if (exact_clearance_ && geometry.all_boxes) return exactStaticClearance(geometry, pose);
  auto& objects = scratch().objects[static_cast<std::size_t>(body)];
  const auto& shapes = geometry.shapes;
  const fcl::Transform3d base = poseTransform(pose);
  DistanceData data;
  for (std::size_t k = 0; k < shapes.size() && data.min_distance > 0.0; ++k) {
    auto& object = *objects[k];
    object.setTransform(base * shapes[k].local);
    object.computeAABB();
    static_manager_->distance(&object, &data, distanceCallback);
  }
  addChecks(data.checks);
  return data.min_distance;
}

double FclCollisionWorld::bodyDistance(BodyId a, const Pose2& pa, BodyId b, const Pose2& pb) const {
  if (!validId(a) || !validId(b)) return std::numeric_limits<double>::max();
  if (!finite(pa) || !finite(pb)) return 0.0;
  const fcl::Transform3d ta = poseTransform(pa), tb = poseTransform(pb);
  double best = std::numeric_limits<double>::max();
  std::uint64_t checks = 0;
  for (const auto& s1 : geometries_[static_cast<std::size_t>(a)].shapes) {
    for (const auto& s2 : geometries_[static_cast<std::size_t>(b)].shapes) {
      fcl::DistanceRequestd request;
      fcl::DistanceResultd result;
      ++checks;
      fcl::distance(s1.geometry.get(), ta * s1.local, s2.geometry.get(), tb * s2.local, request, result);
      best = std::min(best, std::max(0.0, result.min_distance));
    }
  }
  addChecks(checks);
  return best;
}

}  // namespace asymov::geometry::internal
