// WorldModel: roadmaps on demand, other bodies of a geometric state, placement rules.
#include "asymov/hybrid/world_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace asymov::hybrid {

std::uint64_t GeometricState::signature() const {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&h](std::uint64_t v) { h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2); };
  for (const auto& [name, p] : poses) {
    mix(std::hash<std::string>{}(name));
    mix(static_cast<std::uint64_t>(std::llround(p.x * 1000)));
    mix(static_cast<std::uint64_t>(std::llround(p.y * 1000)));
    mix(static_cast<std::uint64_t>(std::llround(p.yaw * 1000)));
  }
  return h;
}

geometry::Pose2 GeometricState::heldObjectPose(const std::string& composed, const geometry::Pose2& robot_pose,
                                               const geometry::Pose2& grasp) const {
  geometry::Pose2 p = robot_pose.compose(grasp);
  auto it = reversed.find(composed);
  if (it != reversed.end() && it->second) p.yaw = geometry::normalizeAngle(p.yaw + M_PI);
  return p;
}

namespace {

// "(door-open d1)" -> ("door-open", {"d1"}), lower-case.
std::pair<std::string, std::vector<std::string>> parseAtom(std::string text) {
  for (auto& c : text) {
    if (c == '(' || c == ')') c = ' ';
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  std::istringstream in(text);
  std::string pred, arg;
  in >> pred;
  std::vector<std::string> args;
  while (in >> arg) args.push_back(arg);
  return {pred, args};
}

}  // namespace

WorldModel::WorldModel(geometry::Scene scene, std::shared_ptr<const geometry::CollisionWorld> world,
                       std::shared_ptr<const symbolic::GroundTask> task,
                       std::shared_ptr<const DomainBinding> binding, WorldSettings settings,
                       std::shared_ptr<RoadmapBackend> backend)
    : scene_(std::move(scene)),
      world_(std::move(world)),
      task_(std::move(task)),
      binding_(std::move(binding)),
      settings_(settings),
      backend_(backend ? std::move(backend) : std::make_shared<EmbeddedRoadmapBackend>()),
      rng_(settings.seed * 7919 + 13) {
  for (const auto& obstacle : scene_.obstacles) {
    if (obstacle.absent_when.empty()) continue;
    Conditional c{world_->obstacleBody(obstacle.name), std::nullopt};
    auto [pred, args] = parseAtom(obstacle.absent_when);
    c.fact = task_->findFact(pred, args);
    conditionals_.push_back(c);
  }
  // Composed robots of identical geometry (the same robot holding identical objects the same way)
  // share one transfer roadmap: it is built against the static environment only, so it serves them
  // all, and growth (learning) for one serves every one. Named after the first in name order.
  if (settings_.share_roadmaps) {
    std::map<std::pair<std::string, std::uint64_t>, std::string> first;
    for (const auto& [name, sb] : binding_->bodies()) {
      if (sb.kind != SymbolicBody::Kind::kComposed) continue;
      auto [it, inserted] = first.emplace(std::make_pair(sb.robot, world_->bodyHash(sb.body)), name);
      if (!inserted) roadmap_keys_[name] = it->second;
    }
  }
}

std::string WorldModel::roadmapKey(const std::string& body) const {
  auto it = roadmap_keys_.find(body);
  return it == roadmap_keys_.end() ? body : it->second;
}

std::optional<RoadmapSpec> WorldModel::roadmapSpec(const std::string& body) const {
  const SymbolicBody* sb = binding_->body(body);
  if (sb == nullptr || sb->kind == SymbolicBody::Kind::kObject) return std::nullopt;
  const geometry::RobotModel* robot = scene_.robot(sb->robot);
  if (robot == nullptr) return std::nullopt;
  RoadmapSpec spec;
  spec.name = body;
  spec.body = sb->body;
  spec.body_name = world_->bodyName(sb->body);
  spec.world = world_;
  roadmap::RoadmapSettings& rs = spec.settings;
  // std::hash<std::string> is the same in every process built with this toolchain (libstdc++'s
  // murmur hash), so the workers receive the same seed the embedded mode uses.
  rs.seed = settings_.seed * 1000003ULL + std::hash<std::string>{}(body) % 1000003ULL;
  rs.steering = robot->steering;
  rs.turning_radius = robot->turning_radius > 0 ? robot->turning_radius : 1.0;
  rs.connection_radius = settings_.connection_radius;
  // Learning actions must be able to add nodes in narrow passages even once the free space looks
  // covered: a generous coverage criterion.
  rs.max_consecutive_failures = 2000;
  spec.type = sb->kind == SymbolicBody::Kind::kComposed ? roadmap::RoadmapType::kTransfer
                                                        : roadmap::RoadmapType::kTransit;
  return spec;
}

void WorldModel::prefetchRoadmaps() {
  std::vector<RoadmapSpec> specs;
  // Robots first (the search needs them first), then the composed robots.
  for (auto kind : {SymbolicBody::Kind::kRobot, SymbolicBody::Kind::kComposed}) {
    for (const auto& [name, sb] : binding_->bodies()) {
      if (sb.kind != kind || roadmaps_.count(name) != 0 || roadmapKey(name) != name) continue;
      if (auto spec = roadmapSpec(name)) specs.push_back(std::move(*spec));
    }
  }
  backend_->prefetch(specs, settings_.initial_nodes);
}

roadmap::Roadmap& WorldModel::roadmapOf(const std::string& body, const Deadline& deadline) {
  const std::string key = roadmapKey(body);
  auto it = roadmaps_.find(key);
  if (it == roadmaps_.end()) {
    auto spec = roadmapSpec(key);
    if (!spec)
      throw std::invalid_argument("WorldModel::roadmapOf: '" + body + "' is not a robot or composed robot");
    auto map = backend_->create(*spec, settings_.initial_nodes, deadline);
    ++version_;
    it = roadmaps_.emplace(key, std::move(map)).first;
  }
  return *it->second;
}

int WorldModel::grow(const std::string& body, int n, const Deadline& deadline) {
  roadmapOf(body, deadline);
  const std::string key = roadmapKey(body);
  int added = backend_->extend(*roadmapSpec(key), roadmaps_.at(key), n, deadline);
  ++version_;
  return added;
}

std::size_t WorldModel::totalNodes() const {
  std::size_t n = 0;
  for (const auto& [name, map] : roadmaps_) n += map->numNodes();
  return n;
}

std::vector<geometry::BodyId> WorldModel::presentObstacles(const symbolic::State& sym) const {
  std::vector<geometry::BodyId> out;
  for (const auto& c : conditionals_) {
    if (c.body == geometry::kNoBody) continue;
    if (c.fact && sym.test(*c.fact)) continue;  // e.g. the door is open
    out.push_back(c.body);
  }
  return out;
}

std::vector<geometry::PlacedBody> WorldModel::others(const GeometricState& gs, const std::string& except,
                                                     const symbolic::State& sym) const {
  std::vector<geometry::PlacedBody> out;
  for (const auto& [name, pose] : gs.poses) {
    if (name == except) continue;
    const SymbolicBody* sb = binding_->body(name);
    if (sb != nullptr) out.push_back({sb->body, pose});
  }
  for (auto body : presentObstacles(sym)) out.push_back({body, geometry::Pose2{}});
  return out;
}

std::optional<geometry::Pose2> WorldModel::initialPose(const std::string& body) const {
  if (const auto* r = scene_.robot(body)) return r->initial;
  if (const auto* o = scene_.object(body)) return o->initial;
  return std::nullopt;
}

StatusOr<GeometricState> WorldModel::initialGeometricState() const {
  GeometricState gs;
  const auto& init = task_->initialState();
  for (std::size_t i = 0; i < task_->facts().size(); ++i) {
    const auto& f = task_->facts()[i];
    if (f.predicate != binding_->onPredicate() || f.args.size() != 2) continue;
    if (!init.test(static_cast<symbolic::FactId>(i))) continue;
    const PositionMeaning* m = binding_->position(f.args[1]);
    auto pose = initialPose(f.args[0]);
    if (m == nullptr || m->kind != PositionKind::kInitial || !pose) {
      return invalidArgument(
          "initial fact " + f.toString() +
          " must name an initial position (is-specific-pos ... init) of a robot or object");
    }
    gs.poses[f.args[0]] = *pose;
  }
  return gs;
}

geometry::Region WorldModel::footprintBounds(const std::string& object, const geometry::Pose2& pose) const {
  geometry::Region b{object, pose.x, pose.x, pose.y, pose.y};
  const auto* model = scene_.object(object);
  if (model == nullptr) return b;
  b.xmin = b.ymin = std::numeric_limits<double>::infinity();
  b.xmax = b.ymax = -std::numeric_limits<double>::infinity();
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  for (const auto& shape : model->shapes) {
    double hx = shape.size_x / 2, hy = shape.size_y / 2;
    if (shape.kind != geometry::Shape::Kind::kBox) hx = hy = shape.size_x;  // radius
    const double so = std::sin(shape.offset.yaw), co = std::cos(shape.offset.yaw);
    for (int k = 0; k < 4; ++k) {
      const double lx = (k & 1 ? hx : -hx), ly = (k & 2 ? hy : -hy);
      const double bx = shape.offset.x + co * lx - so * ly, by = shape.offset.y + so * lx + co * ly;
      const double wx = pose.x + c * bx - s * by, wy = pose.y + s * bx + c * by;
      b.xmin = std::min(b.xmin, wx), b.xmax = std::max(b.xmax, wx);
      b.ymin = std::min(b.ymin, wy), b.ymax = std::max(b.ymax, wy);
    }
  }
  return b;
}

bool WorldModel::footprintInside(const std::string& object, const geometry::Pose2& pose,
                                 const geometry::Region& r) const {
  if (scene_.object(object) == nullptr) return false;
  // Every corner inside the (axis-aligned) region <=> their bounds inside it.
  const geometry::Region b = footprintBounds(object, pose);
  return r.contains(b.xmin, b.ymin) && r.contains(b.xmax, b.ymax);
}

bool WorldModel::validPlacement(const std::string& object, const geometry::Pose2& pose) const {
  const auto* model = scene_.object(object);
  if (model == nullptr) return false;
  if (!world_->isStaticValid(world_->objectBody(object), pose)) return false;
  if (model->placement_regions.empty()) return true;
  return std::any_of(model->placement_regions.begin(), model->placement_regions.end(),
                     [&](const std::string& name) {
                       const auto* r = scene_.region(name);
                       return r != nullptr && footprintInside(object, pose, *r);
                     });
}

}  // namespace asymov::hybrid
