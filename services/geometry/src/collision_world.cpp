// CollisionWorld: the backend-independent body table (ids, names, shapes, hashes) and isValid.
#include "asymov/geometry/collision_world.h"

#include <cmath>

#include "fcl_collision_world.h"
#include "hash.h"

namespace asymov::geometry {
namespace {

Shape transformed(const Shape& s, const Pose2& by) {
  Shape out = s;
  const Pose2 p = by.compose(Pose2{s.offset.x, s.offset.y, s.offset.yaw});
  out.offset = Offset3{p.x, p.y, s.offset.z, p.yaw};
  return out;
}

std::uint64_t hashShapes(const std::vector<Shape>& shapes) {
  internal::Hasher h;
  h.integer(shapes.size());
  for (const auto& s : shapes) h.shape(s);
  return h.value();
}

const std::vector<Shape> kNoShapes;
const std::string kNoCondition;

}  // namespace

StatusOr<std::shared_ptr<const CollisionWorld>> CollisionWorld::create(const Scene& scene) {
  return internal::FclCollisionWorld::build(scene);
}

Status CollisionWorld::buildBodies(const Scene& scene) {
  bounds_ = scene.bounds;
  bodies_.clear();
  for (const auto& r : scene.robots) {
    BodyInfo b;
    b.name = r.name;
    b.kind = BodyKind::kRobot;
    b.shapes = r.shapes;
    bodies_.push_back(std::move(b));
  }
  first_object_ = bodyCount();
  for (const auto& o : scene.objects) {
    BodyInfo b;
    b.name = o.name;
    b.kind = BodyKind::kObject;
    b.shapes = o.shapes;
    bodies_.push_back(std::move(b));
  }
  first_obstacle_ = bodyCount();
  static_obstacle_names_.clear();
  internal::Hasher env;
  env.number(bounds_.xmin);
  env.number(bounds_.xmax);
  env.number(bounds_.ymin);
  env.number(bounds_.ymax);
  for (const auto& o : scene.obstacles) {
    if (o.absent_when.empty()) {
      static_obstacle_names_.push_back(o.name);
      env.text(o.name);
      for (const auto& s : o.shapes) env.shape(s);
      continue;
    }
    BodyInfo b;
    b.name = o.name;
    b.kind = BodyKind::kObstacle;
    b.shapes = o.shapes;
    b.condition = o.absent_when;
    bodies_.push_back(std::move(b));
  }
  geometry_hash_ = env.value();
  first_composed_ = bodyCount();
  for (const auto& g : scene.grasps) {
    const BodyId robot = robotBody(g.robot);
    const BodyId object = objectBody(g.object);
    if (robot == kNoBody) return invalidArgument("grasp names unknown robot '" + g.robot + "'");
    if (object == kNoBody) return invalidArgument("grasp names unknown object '" + g.object + "'");
    for (int reversed = 0; reversed < (g.both_ends ? 2 : 1); ++reversed) {
      BodyInfo b;
      b.name = g.robot + "-" + g.object + (reversed ? "~" : "");
      b.kind = BodyKind::kComposed;
      b.robot = robot;
      b.object = object;
      b.grasp = g.object_in_robot;
      if (reversed) b.grasp.yaw = normalizeAngle(b.grasp.yaw + M_PI);
      b.shapes = bodies_[static_cast<std::size_t>(robot)].shapes;
      for (const auto& s : bodies_[static_cast<std::size_t>(object)].shapes)
        b.shapes.push_back(transformed(s, b.grasp));
      bodies_.push_back(std::move(b));
    }
  }
  for (auto& b : bodies_) b.hash = hashShapes(b.shapes);
  return Status::ok();
}

BodyId CollisionWorld::robotBody(std::string_view robot) const {
  for (BodyId i = 0; i < first_object_; ++i) {
    if (bodies_[static_cast<std::size_t>(i)].name == robot) return i;
  }
  return kNoBody;
}

BodyId CollisionWorld::objectBody(std::string_view object) const {
  for (BodyId i = first_object_; i < first_obstacle_; ++i) {
    if (bodies_[static_cast<std::size_t>(i)].name == object) return i;
  }
  return kNoBody;
}

BodyId CollisionWorld::obstacleBody(std::string_view obstacle) const {
  for (BodyId i = first_obstacle_; i < first_composed_; ++i) {
    if (bodies_[static_cast<std::size_t>(i)].name == obstacle) return i;
  }
  return kNoBody;
}

BodyId CollisionWorld::composedBody(std::string_view robot, std::string_view object, bool reversed) const {
  const BodyId r = robotBody(robot), o = objectBody(object);
  if (r == kNoBody || o == kNoBody) return kNoBody;
  for (BodyId i = first_composed_; i < bodyCount(); ++i) {
    const auto& b = bodies_[static_cast<std::size_t>(i)];
    if (b.robot == r && b.object == o && b.name.ends_with('~') == reversed) return i;
  }
  return kNoBody;
}

std::string CollisionWorld::bodyName(BodyId body) const {
  return validId(body) ? bodies_[static_cast<std::size_t>(body)].name : std::string();
}

BodyKind CollisionWorld::bodyKind(BodyId body) const {
  return validId(body) ? bodies_[static_cast<std::size_t>(body)].kind : BodyKind::kObstacle;
}

const std::vector<Shape>& CollisionWorld::bodyShapes(BodyId body) const {
  return validId(body) ? bodies_[static_cast<std::size_t>(body)].shapes : kNoShapes;
}

BodyId CollisionWorld::composedRobot(BodyId body) const {
  return validId(body) ? bodies_[static_cast<std::size_t>(body)].robot : kNoBody;
}

BodyId CollisionWorld::composedObject(BodyId body) const {
  return validId(body) ? bodies_[static_cast<std::size_t>(body)].object : kNoBody;
}

Pose2 CollisionWorld::composedGrasp(BodyId body) const {
  return validId(body) ? bodies_[static_cast<std::size_t>(body)].grasp : Pose2{};
}

const std::string& CollisionWorld::obstacleCondition(BodyId body) const {
  return validId(body) ? bodies_[static_cast<std::size_t>(body)].condition : kNoCondition;
}

std::uint64_t CollisionWorld::bodyHash(BodyId body) const {
  return validId(body) ? bodies_[static_cast<std::size_t>(body)].hash : 0;
}

bool CollisionWorld::isValid(BodyId body, const Pose2& pose, std::span<const PlacedBody> others,
                             bool allow_grasp_overlap) const {
  if (!isStaticValid(body, pose)) return false;
  for (const auto& other : others) {
    if (other.body == body) continue;
    if (collide(body, pose, other.body, other.pose, allow_grasp_overlap)) return false;
  }
  return true;
}

}  // namespace asymov::geometry
