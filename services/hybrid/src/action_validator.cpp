// ActionValidator: geometric validation of motions, compositions, decompositions and symbolic actions.
#include "asymov/hybrid/action_validator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace asymov::hybrid {

namespace {

using geometry::Pose2;

bool samePose(const Pose2& a, const Pose2& b, double tol = 1e-4) {
  return geometry::distance(a, b) <= tol && geometry::angleDistance(a, b) <= tol;
}

Pose2 flipped(const Pose2& p) { return {p.x, p.y, geometry::normalizeAngle(p.yaw + std::numbers::pi)}; }

// The robot configurations that grasp an object at object_pose (either end where allowed).
std::vector<Pose2> graspConfigurations(const geometry::GraspModel& grasp, const Pose2& object_pose) {
  const Pose2 inv = grasp.object_in_robot.inverse();
  std::vector<Pose2> out{object_pose.compose(inv)};
  if (grasp.both_ends) out.push_back(flipped(object_pose).compose(inv));
  return out;
}

}  // namespace

std::vector<GeometricState> ActionValidator::apply(const symbolic::State& sym, symbolic::ActionId action,
                                                   const GeometricState& gs,
                                                   const std::vector<Pose2>& excluded, int max_results,
                                                   const Deadline& deadline, ValidationFailure* failure,
                                                   const Corridor* keep_clear) {
  ValidationFailure local;
  ValidationFailure& fail = failure ? *failure : local;
  fail = {};
  const ActionMeaning& m = meanings_[static_cast<std::size_t>(action)];
  std::vector<GeometricState> out;
  const auto& binding = model_.binding();
  switch (m.kind) {
    case ActionMeaning::Kind::kUnsupported:
      fail.reason = ValidationFailure::Reason::kUnsupported;
      fail.message = m.why_unsupported;
      return out;
    case ActionMeaning::Kind::kSymbolic:
      out.push_back(gs);
      out.back().motion = nullptr;
      break;
    case ActionMeaning::Kind::kMotion:
      out = applyMotion(sym, m, gs, excluded, max_results, deadline, &fail, keep_clear);
      break;
    case ActionMeaning::Kind::kCompose: {
      // roadmap_switch TI -> TA: the robot node + the object configuration give the composed node.
      auto r = gs.poses.find(m.robot), o = gs.poses.find(m.object);
      const SymbolicBody* composed = binding.body(m.body);
      if (r == gs.poses.end() || o == gs.poses.end() || composed == nullptr) {
        fail.reason = ValidationFailure::Reason::kGraspMismatch;
        fail.message = "robot or object has no configuration";
        return out;
      }
      const Pose2 held = r->second.compose(composed->grasp->object_in_robot);
      const bool forward = samePose(held, o->second);
      const bool backward = !forward && composed->grasp->both_ends && samePose(flipped(held), o->second);
      if (!forward && !backward) {
        fail.reason = ValidationFailure::Reason::kGraspMismatch;
        fail.message = m.robot + " is not at a grasp configuration of " + m.object;
        return out;
      }
      GeometricState next = gs;
      next.motion = nullptr;
      next.pending_grasp.erase(m.robot);  // the grasp that justified the forks under the object
      next.poses.erase(m.robot);
      next.poses.erase(m.object);
      next.poses[m.body] = r->second;
      next.reversed[m.body] = backward;
      out.push_back(std::move(next));
      break;
    }
    case ActionMeaning::Kind::kDecompose: {
      // roadmap_switch TA -> TI: the object is put down at the grasp transform.
      auto c = gs.poses.find(m.body);
      const SymbolicBody* composed = binding.body(m.body);
      if (c == gs.poses.end() || composed == nullptr) {
        fail.reason = ValidationFailure::Reason::kGraspMismatch;
        fail.message = m.body + " has no configuration";
        return out;
      }
      const Pose2 placed = gs.heldObjectPose(m.body, c->second, composed->grasp->object_in_robot);
      const PositionMeaning* target = binding.position(m.object_position);
      bool ok = model_.validPlacement(m.object, placed);
      if (ok && target != nullptr && !target->region.empty()) {
        ok = model_.footprintInside(m.object, placed, *model_.scene().region(target->region));
      }
      if (!ok) {
        fail.reason = ValidationFailure::Reason::kBadPlacement;
        fail.message = m.object + " cannot be put down there";
        return out;
      }
      GeometricState next = gs;
      next.motion = nullptr;
      next.poses.erase(m.body);
      next.reversed.erase(m.body);
      next.poses[m.object] = placed;
      next.poses[m.robot] = c->second;
      out.push_back(std::move(next));
      break;
    }
  }
  if (!out.empty() && m.kind == ActionMeaning::Kind::kSymbolic) {
    const symbolic::State child = model_.task().successor(sym, action);
    if (!checkConditionalObstacles(child, out.front())) {
      fail.reason = ValidationFailure::Reason::kBlocked;
      fail.message = "an obstacle that appears would collide with a body";
      out.clear();
    }
  }
  return out;
}

std::vector<GeometricState> ActionValidator::applyTo(const symbolic::State& sym, symbolic::ActionId action,
                                                     const GeometricState& gs, const Pose2& target,
                                                     const Deadline& deadline, bool allow_target_overlap) {
  const ActionMeaning& m = meanings_[static_cast<std::size_t>(action)];
  if (m.kind != ActionMeaning::Kind::kMotion) return apply(sym, action, gs, {}, 1, deadline, nullptr);
  ValidationFailure failure;
  return applyMotion(sym, m, gs, {}, 1, deadline, &failure, nullptr, &target, allow_target_overlap);
}

std::optional<Pose2> ActionValidator::standOff(const std::string& robot, const Pose2& pose,
                                               const std::string& object, const Pose2& object_pose) const {
  const SymbolicBody* r = model_.binding().body(robot);
  const SymbolicBody* o = model_.binding().body(object);
  if (r == nullptr || o == nullptr) return std::nullopt;
  const auto& world = model_.world();
  constexpr double kStep = 0.05, kMaxBackOff = 1.5;  // m
  for (double back = kStep; back <= kMaxBackOff + 1e-9; back += kStep) {
    const Pose2 q{pose.x - back * std::cos(pose.yaw), pose.y - back * std::sin(pose.yaw), pose.yaw};
    if (!world.collide(r->body, q, o->body, object_pose, /*allow_grasp_overlap=*/false) &&
        world.isStaticValid(r->body, q))
      return q;
  }
  return std::nullopt;
}

bool ActionValidator::graspableAt(const std::string& robot, const std::string& object,
                                  const Pose2& pose) const {
  const geometry::GraspModel* grasp = model_.scene().grasp(robot, object);
  const SymbolicBody* r = model_.binding().body(robot);
  if (grasp == nullptr || r == nullptr) return false;
  const auto configurations = graspConfigurations(*grasp, pose);
  return std::any_of(configurations.begin(), configurations.end(),
                     [&](const Pose2& q) { return model_.world().isStaticValid(r->body, q); });
}

bool ActionValidator::reachableGraspAt(const std::string& robot, const Pose2& from, const std::string& object,
                                       const Pose2& pose) {
  const geometry::GraspModel* grasp = model_.scene().grasp(robot, object);
  const SymbolicBody* r = model_.binding().body(robot);
  if (grasp == nullptr || r == nullptr) return false;
  constexpr double kCell = 0.25, kNear = 0.5;
  auto key = [](long ix, long iy) { return (static_cast<std::int64_t>(ix) << 32) ^ (iy & 0xffffffff); };
  roadmap::Roadmap& map = model_.roadmapOf(robot, Deadline::never());
  if (reach_cells_.robot != robot || !samePose(reach_cells_.from, from, 1e-9) ||
      reach_cells_.nodes != map.numNodes()) {
    reach_cells_.robot = robot;
    reach_cells_.from = from;
    reach_cells_.cells.clear();
    const auto start = map.addNode(from);
    reach_cells_.nodes = map.numNodes();
    if (start) {
      const long span = static_cast<long>(std::ceil(kNear / kCell));
      for (std::size_t i = 0; i < map.numNodes(); ++i) {
        const auto id = static_cast<roadmap::NodeId>(i);
        if (!map.sameComponent(id, *start)) continue;
        const Pose2& q = map.node(id);
        const long cx = std::lround(q.x / kCell), cy = std::lround(q.y / kCell);
        for (long dx = -span; dx <= span; ++dx) {
          for (long dy = -span; dy <= span; ++dy) {
            if (std::hypot(dx * kCell, dy * kCell) <= kNear) reach_cells_.cells.insert(key(cx + dx, cy + dy));
          }
        }
      }
    }
  }
  for (const auto& q : graspConfigurations(*grasp, pose)) {
    if (!model_.world().isStaticValid(r->body, q)) continue;
    if (reach_cells_.cells.count(key(std::lround(q.x / kCell), std::lround(q.y / kCell))) != 0) return true;
  }
  return false;
}

bool ActionValidator::checkConditionalObstacles(const symbolic::State& child,
                                                const GeometricState& gs) const {
  const auto& world = model_.world();
  for (auto obstacle : model_.presentObstacles(child)) {
    for (const auto& [name, pose] : gs.poses) {
      const SymbolicBody* sb = model_.binding().body(name);
      if (sb != nullptr && world.collide(sb->body, pose, obstacle, Pose2{})) return false;
    }
  }
  return true;
}

std::vector<roadmap::NodeId> ActionValidator::accessibility(
    const ActionMeaning& m, const PositionMeaning& target, roadmap::Roadmap& map, const GeometricState& gs,
    const std::vector<geometry::PlacedBody>& others, const std::vector<geometry::BodyId>& allow,
    const Corridor* keep_clear, Placement placement, bool* packed_only) {
  std::vector<roadmap::NodeId> out;
  const auto& scene = model_.scene();
  const auto& world = model_.world();
  const SymbolicBody* sb = model_.binding().body(m.body);
  // Does body at pose stay out of the corridor a later motion needs? The mover's own corridor (a
  // payload put down before the wall is open) counts beyond its first stretch: put down on its own
  // way, the payload would block the robots that open it.
  auto clearOf = [&](const Corridor& c, geometry::BodyId body, const Pose2& pose) {
    constexpr double kOwnStart = 2.0;  // m of its own corridor the mover may stand on
    const bool own = c.body == sb->body;
    for (const auto& q : c.poses) {
      if (own && geometry::distance(q, c.poses.front()) < kOwnStart) continue;
      if (world.collide(body, pose, c.body, q)) return false;
    }
    return true;
  };
  auto clearOfCorridor = [&](geometry::BodyId body, const Pose2& pose) {
    return keep_clear == nullptr || clearOf(*keep_clear, body, pose);
  };
  auto clearOfSoftCorridors = [&](geometry::BodyId body, const Pose2& pose) {
    if (soft_corridors_ == nullptr) return true;
    return std::all_of(soft_corridors_->begin(), soft_corridors_->end(),
                       [&](const Corridor& c) { return clearOf(c, body, pose); });
  };
  auto addIfFree = [&](const Pose2& q) {
    auto node = map.addNode(q);
    if (node && map.nodeFreeOf(*node, others, allow) && clearOfCorridor(sb->body, map.node(*node)) &&
        std::find(out.begin(), out.end(), *node) == out.end()) {
      out.push_back(*node);
    }
  };
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  switch (target.kind) {
    case PositionKind::kInitial: {
      if (auto pose = model_.initialPose(m.body)) addIfFree(*pose);
      break;
    }
    case PositionKind::kGraspApproach:
    case PositionKind::kAfterRelease: {
      auto o = gs.poses.find(target.object);
      const geometry::GraspModel* grasp = scene.grasp(sb->robot, target.object);
      if (o == gs.poses.end() || grasp == nullptr) break;
      for (const auto& q : graspConfigurations(*grasp, o->second)) {
        // Pre-grasp configurations straight behind the grasp one: the last stretch of the approach
        // slides the forks in along the robot's axis (a car-like robot cannot curve into a pallet).
        for (double back : {1.0, 2.0}) map.addNode(q.compose(Pose2{-back, 0.0, 0.0}));
        addIfFree(q);
      }
      break;
    }
    case PositionKind::kInRegion: {
      const geometry::Region* region = scene.region(target.region);
      if (region == nullptr) break;
      auto collect = [&] {
        out.clear();
        for (std::size_t i = 0; i < map.numNodes(); ++i) {
          const Pose2& q = map.node(static_cast<roadmap::NodeId>(i));
          if (region->contains(q.x, q.y) && map.nodeFreeOf(static_cast<roadmap::NodeId>(i), others, allow) &&
              clearOfCorridor(sb->body, q)) {
            out.push_back(static_cast<roadmap::NodeId>(i));
          }
        }
      };
      collect();
      if (out.size() < 3) {
        for (int k = 0; k < model_.settings().region_samples; ++k) {
          Pose2 q{region->xmin + unit(model_.rng()) * (region->xmax - region->xmin),
                  region->ymin + unit(model_.rng()) * (region->ymax - region->ymin),
                  geometry::normalizeAngle(unit(model_.rng()) * 2 * std::numbers::pi)};
          map.addNode(q);
        }
        collect();
      }
      break;
    }
    case PositionKind::kRelease: {
      const geometry::Region* region = target.region.empty() ? nullptr : scene.region(target.region);
      const Pose2 grasp = sb->grasp->object_in_robot;
      const geometry::BodyId object_body = world.objectBody(target.object);
      // Soft preference, dropped when no element meets it: clear of the corridors goal motions need.
      bool soft =
          placement == Placement::kPreferred && soft_corridors_ != nullptr && !soft_corridors_->empty();
      // Soft too: an object put down anywhere stays out of the regions other objects must be
      // delivered into (B3: a red box parked in the blue zone's corner left no room for the third blue).
      std::vector<const geometry::Region*> zones;
      if (region == nullptr && placement == Placement::kPreferred) {
        for (const auto& z : delivery_zones_) {
          if (z.object != target.object && std::find(zones.begin(), zones.end(), z.region) == zones.end())
            zones.push_back(z.region);
        }
      }
      bool avoid_zones = !zones.empty();
      auto placementOk = [&](const Pose2& q) {
        const Pose2 placed = gs.heldObjectPose(m.body, q, grasp);
        if (region != nullptr && !model_.footprintInside(target.object, placed, *region)) return false;
        if (avoid_zones) {
          const geometry::Region b = model_.footprintBounds(target.object, placed);
          for (const auto* z : zones) {
            if (b.xmax > z->xmin && b.xmin < z->xmax && b.ymax > z->ymin && b.ymin < z->ymax) return false;
          }
        }
        if (!model_.validPlacement(target.object, placed)) return false;
        if (graspable_by_ != nullptr && graspable_by_->object == target.object &&
            !(graspable_by_->unreachable
                  ? reachableGraspAt(graspable_by_->robot, graspable_by_->from, target.object, placed)
                  : graspableAt(graspable_by_->robot, target.object, placed)))
          return false;
        if (!clearOfCorridor(object_body, placed)) return false;
        if (soft && !clearOfSoftCorridors(object_body, placed)) return false;
        for (const auto& other : others) {
          if (world.collide(object_body, placed, other.body, other.pose)) return false;
        }
        return true;
      };
      // Packed placements (region put-downs), as roadmap nodes from either end of the object.
      std::unordered_set<roadmap::NodeId> packed;
      const Pose2 inv = grasp.inverse();
      if (region != nullptr) {
        for (const Pose2& p : packedPlacements(target.object, object_body, *region, others)) {
          for (const Pose2& placed : {p, flipped(p)}) {
            if (auto id = map.addNode(placed.compose(inv))) packed.insert(*id);
          }
        }
      }
      auto collect = [&] {
        out.clear();
        // Lazy choice first: put the object down where the robot already is.
        if (auto start = map.addNode(gs.poses.at(m.body)); start && placementOk(map.node(*start)))
          out.push_back(*start);
        for (std::size_t i = 0; i < map.numNodes(); ++i) {
          auto id = static_cast<roadmap::NodeId>(i);
          if (!out.empty() && out.front() == id) continue;
          if (placementOk(map.node(id)) && map.nodeFreeOf(id, others, allow)) out.push_back(id);
        }
      };
      collect();
      if (out.empty() && soft) {
        soft = false;  // no place clear of every corridor: anywhere will do
        collect();
      }
      if (out.empty() && avoid_zones) {
        avoid_zones = false;  // no place outside the delivery zones
        collect();
      }
      if (region != nullptr && out.size() < 3) {
        for (int k = 0; k < model_.settings().region_samples; ++k) {
          const double yaw = std::numbers::pi / 2 * std::floor(unit(model_.rng()) * 4);
          Pose2 placed{region->xmin + unit(model_.rng()) * (region->xmax - region->xmin),
                       region->ymin + unit(model_.rng()) * (region->ymax - region->ymin),
                       geometry::normalizeAngle(yaw)};
          if (!model_.footprintInside(target.object, placed, *region)) continue;
          map.addNode(placed.compose(inv));
        }
        collect();
      }
      if (region != nullptr && placement == Placement::kPreferred && !packed.empty()) {
        // Soft preference: the packed places, when one is free (else any place in the region).
        std::vector<roadmap::NodeId> snug;
        for (auto id : out) {
          if (packed.count(id)) snug.push_back(id);
        }
        if (!snug.empty() && snug.size() < out.size()) {
          out = std::move(snug);
          if (packed_only != nullptr) *packed_only = true;
        }
      }
      break;
    }
    case PositionKind::kAfterGrasp:
    case PositionKind::kPlaced:
      break;  // not a motion target
  }
  return out;
}

std::vector<ActionValidator::DeliveryZone> ActionValidator::deliveryZones(const WorldModel& model) {
  std::vector<DeliveryZone> out;
  for (const auto& entry : model.binding().positions()) {
    const auto& pm = entry.second;  // not a binding: the lambda below captures it (clang 14)
    if ((pm.kind != PositionKind::kPlaced && pm.kind != PositionKind::kRelease) || pm.region.empty())
      continue;
    const geometry::Region* z = model.scene().region(pm.region);
    if (z == nullptr) continue;
    if (std::none_of(out.begin(), out.end(),
                     [&](const DeliveryZone& d) { return d.object == pm.object && d.region == z; }))
      out.push_back({pm.object, z});
  }
  return out;
}

const std::vector<Pose2>& ActionValidator::packedPlacements(const std::string& object,
                                                            geometry::BodyId object_body,
                                                            const geometry::Region& region,
                                                            const std::vector<geometry::PlacedBody>& others) {
  const auto& world = model_.world();
  // Only bodies near the region can touch a placement inside it.
  constexpr double kNear = 3.0;  // m beyond the region
  std::vector<geometry::PlacedBody> near;
  std::uint64_t key =
      std::hash<std::string>{}(object)*0x9e3779b97f4a7c15ULL ^ std::hash<std::string>{}(region.name);
  for (const auto& o : others) {
    if (o.pose.x < region.xmin - kNear || o.pose.x > region.xmax + kNear || o.pose.y < region.ymin - kNear ||
        o.pose.y > region.ymax + kNear)
      continue;
    near.push_back(o);
    for (long v : {static_cast<long>(o.body), std::lround(o.pose.x * 100), std::lround(o.pose.y * 100),
                   std::lround(o.pose.yaw * 100)})
      key = (key ^ static_cast<std::uint64_t>(v)) * 1099511628211ULL;
  }
  if (packed_cache_.size() > 20000) packed_cache_.clear();  // bounded memory; entries are cheap to redo
  auto [it, fresh] = packed_cache_.try_emplace(key);
  if (!fresh) return it->second;
  std::vector<Pose2>& out = it->second;
  constexpr double kStep = 0.05;  // m
  auto free = [&](const Pose2& p) {
    for (const auto& o : near) {
      if (world.collide(object_body, p, o.body, o.pose)) return false;
    }
    return model_.validPlacement(object, p);
  };
  for (const double yaw : {0.0, std::numbers::pi / 2}) {
    const geometry::Region b = model_.footprintBounds(object, Pose2{0, 0, yaw});
    const double x_lo = region.xmin - b.xmin, x_hi = region.xmax - b.xmax;
    const double y_lo = region.ymin - b.ymin, y_hi = region.ymax - b.ymax;
    if (x_lo > x_hi || y_lo > y_hi) continue;
    const int nx = static_cast<int>(std::floor((x_hi - x_lo) / kStep)) + 1;
    const int ny = static_cast<int>(std::floor((y_hi - y_lo) / kStep)) + 1;
    for (const double sx : {1.0, -1.0}) {
      for (const double sy : {1.0, -1.0}) {
        for (const bool rows_along_x : {true, false}) {
          const int outer = rows_along_x ? ny : nx, inner = rows_along_x ? nx : ny;
          bool found = false;
          for (int a = 0; a < outer && !found; ++a) {
            for (int c = 0; c < inner && !found; ++c) {
              const int i = rows_along_x ? c : a, j = rows_along_x ? a : c;
              const Pose2 p{sx > 0 ? x_lo + i * kStep : x_hi - i * kStep,
                            sy > 0 ? y_lo + j * kStep : y_hi - j * kStep, yaw};
              if (!free(p)) continue;
              found = true;
              if (std::none_of(out.begin(), out.end(), [&](const Pose2& q) { return samePose(p, q); }))
                out.push_back(p);
            }
          }
        }
      }
    }
  }
  return out;
}

bool ActionValidator::densifyAround(roadmap::Roadmap& map, const Pose2& q) {
  // Up to kWanted nodes within kRadius of q (counting those already there).
  constexpr double kRadius = 3.0;  // m
  constexpr std::size_t kWanted = 40;
  const std::size_t have = map.nodesNear(q, kRadius).size();
  if (have >= kWanted) return false;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t added = 0;
  for (std::size_t k = 0; k < 3 * (kWanted - have) && have + added < kWanted; ++k) {
    const double r = kRadius * std::sqrt(unit(model_.rng())), a = 2 * std::numbers::pi * unit(model_.rng());
    const Pose2 sample{q.x + r * std::cos(a), q.y + r * std::sin(a),
                       geometry::normalizeAngle(2 * std::numbers::pi * unit(model_.rng()))};
    const std::size_t before = map.numNodes();
    if (map.addNode(sample) && map.numNodes() > before) ++added;
  }
  stats_.densified_nodes += added;
  return added > 0;
}

std::vector<GeometricState> ActionValidator::applyMotion(
    const symbolic::State& sym, const ActionMeaning& m, const GeometricState& gs,
    const std::vector<Pose2>& excluded, int max_results, const Deadline& deadline, ValidationFailure* failure,
    const Corridor* keep_clear, const Pose2* forced_target, bool allow_target_overlap) {
  // The attempts of one motion, in order: the put-down places the soft preferences want (clear of
  // the corridors goal motions need, packed into the region); when none was reached and the
  // preferences were in play, the same after densifying the roadmap around the robot once (the
  // sparse roadmap may only lack nodes where it stands: in the gap it opened in a wall of crates);
  // then any place. An attempt that inserted a free corridor into the roadmap is repeated as it was.
  // After a densified attempt that failed, any place is tried (twice when the densified attempt's
  // own fallback to any place failed too: the order this had as nested calls; dropping the repeat
  // changed 4 of 36 benchmark plans, so it stays until measured on its own).
  Placement placement = Placement::kPreferred;
  bool densified = false;
  int anywhere_owed = 0;  // attempts at any place still owed after a densified one
  while (true) {
    AttemptNext next = AttemptNext::kDone;
    auto out = attemptMotion(sym, m, gs, excluded, max_results, deadline, failure, keep_clear, forced_target,
                             allow_target_overlap, placement, &next);
    if (next == AttemptNext::kAgain) continue;
    if (next == AttemptNext::kPreferredUnreached) {
      if (!densified && soft_corridors_ != nullptr && !soft_corridors_->empty() &&
          densifyAround(model_.roadmapOf(m.body, deadline), gs.poses.at(m.body))) {
        densified = true;
        ++anywhere_owed;
        continue;  // the preferred places again, with the new nodes
      }
      placement = Placement::kAnywhere;
      continue;
    }
    if (!out.empty() || anywhere_owed == 0) return out;
    --anywhere_owed;
    placement = Placement::kAnywhere;
  }
}

std::vector<GeometricState> ActionValidator::attemptMotion(
    const symbolic::State& sym, const ActionMeaning& m, const GeometricState& gs,
    const std::vector<Pose2>& excluded, int max_results, const Deadline& deadline, ValidationFailure* failure,
    const Corridor* keep_clear, const Pose2* forced_target, bool allow_target_overlap, Placement placement,
    AttemptNext* next) {
  *next = AttemptNext::kDone;
  std::vector<GeometricState> out;
  const auto& binding = model_.binding();
  const SymbolicBody* sb = binding.body(m.body);
  const PositionMeaning* target = binding.position(m.to);
  const PositionMeaning* source = binding.position(m.from);
  auto current = gs.poses.find(m.body);
  if (sb == nullptr || target == nullptr || current == gs.poses.end() ||
      sb->kind == SymbolicBody::Kind::kObject) {
    failure->reason = ValidationFailure::Reason::kUnsupported;
    failure->message = m.body + " cannot move by itself";
    return out;
  }
  roadmap::Roadmap& map = model_.roadmapOf(m.body, deadline);
  auto start = map.addNode(current->second);
  if (!start) {
    failure->reason = ValidationFailure::Reason::kNoStaticPath;
    failure->message = m.body + " is not at a statically valid configuration";
    return out;
  }
  std::vector<geometry::PlacedBody> others = model_.others(gs, m.body, sym);
  if (target->kind == PositionKind::kAfterRelease || target->kind == PositionKind::kAfterGrasp ||
      target->kind == PositionKind::kPlaced) {
    failure->reason = ValidationFailure::Reason::kUnsupported;
    failure->message = m.to + " is reached by a grasp or ungrasp, not by a motion";
    return out;
  }
  // The forks may slide under the object about to be grasped, or just put down.
  std::vector<geometry::BodyId> allow;
  if (target->kind == PositionKind::kGraspApproach && allow_target_overlap) {
    const SymbolicBody* o = binding.body(target->object);
    auto at = gs.poses.find(target->object);
    // A replayed motion to a stand-off pose (forks out) may not slide under the object on its way.
    const bool overlaps = forced_target == nullptr || o == nullptr || at == gs.poses.end() ||
                          model_.world().collide(sb->body, *forced_target, o->body, at->second, false);
    if (o != nullptr && overlaps) allow.push_back(o->body);
  }
  if (source != nullptr && source->kind == PositionKind::kAfterRelease) {
    if (const SymbolicBody* o = binding.body(source->object)) allow.push_back(o->body);
    // The forks are under the object just put down: the way out is straight back, which a sparse
    // roadmap rarely has (the pre-grasp nodes of an approach, mirrored).
    for (double back : {1.0, 2.0}) map.addNode(current->second.compose(Pose2{-back, 0.0, 0.0}));
  }
  std::vector<roadmap::NodeId> candidates;
  bool packed_only = false;  // put-down places narrowed to the packed ones
  if (forced_target != nullptr) {
    if (auto node = map.addNode(*forced_target); node && map.nodeFreeOf(*node, others, allow))
      candidates.push_back(*node);
  } else {
    candidates = accessibility(m, *target, map, gs, others, allow, keep_clear, placement, &packed_only);
  }
  std::erase_if(candidates, [&](roadmap::NodeId id) {
    return std::any_of(excluded.begin(), excluded.end(),
                       [&](const Pose2& e) { return samePose(e, map.node(id), 1e-3); });
  });
  if (!least_commitment_ && candidates.size() > 1) {
    std::shuffle(candidates.begin(), candidates.end(), model_.rng());
    candidates.erase(candidates.begin() + 1, candidates.end());
  }
  const bool had_candidates = !candidates.empty();
  const std::vector<roadmap::NodeId> valid_candidates = candidates;
  while (!candidates.empty() && static_cast<int>(out.size()) < max_results && !deadline.expired()) {
    roadmap::QueryStats qs;
    ++stats_.motion_queries;
    auto path = map.shortestPathToAny(*start, candidates, others, deadline, &qs, allow);
    stats_.collision_checks += qs.collision_checks;
    if (!path) break;
    GeometricState next = gs;
    const roadmap::NodeId reached = path->nodes.back();
    next.poses[m.body] = map.node(reached);
    // Driving off from under an object without grasping it leaves an approach that the plan must
    // repair (repairApproaches: it ends at a stand-off pose instead).
    next.pending_grasp.erase(m.body);
    if (target->kind == PositionKind::kGraspApproach) {
      const SymbolicBody* o = binding.body(target->object);
      auto at = gs.poses.find(target->object);
      if (o != nullptr && at != gs.poses.end() &&
          model_.world().collide(sb->body, map.node(reached), o->body, at->second,
                                 /*allow_grasp_overlap=*/false)) {
        next.pending_grasp[m.body] = target->object;
      }
    }
    auto record = std::make_shared<MotionRecord>();
    record->body = m.body;
    record->path = std::move(*path);
    record->others = others;
    record->allow_overlap = allow;
    next.motion = std::move(record);
    out.push_back(std::move(next));
    std::erase(candidates, reached);
  }
  if (!out.empty()) return out;
  const bool corridors = soft_corridors_ != nullptr && !soft_corridors_->empty();
  if (target->kind == PositionKind::kRelease && placement == Placement::kPreferred && had_candidates &&
      (corridors || packed_only)) {
    *next = AttemptNext::kPreferredUnreached;  // the preferred places were not reached
    return out;
  }
  // Diagnose for the search: learning helps when the roadmap lacks nodes or connectivity;
  // clearing blockers helps when other bodies are in the way.
  std::vector<roadmap::NodeId> all;
  if (forced_target != nullptr) {
    if (auto node = map.addNode(*forced_target)) all.push_back(*node);
  } else if (target->kind == PositionKind::kRelease && had_candidates) {
    // Places to put the object down exist but none was reached: the way to those places is what
    // is blocked (the static list would include places where the object itself collides).
    all = valid_candidates;
  } else {
    all = accessibility(m, *target, map, gs, {}, allow, nullptr, placement);
  }
  if (!had_candidates && (all.empty() || forced_target != nullptr)) {
    failure->reason = ValidationFailure::Reason::kNoCandidates;
    failure->message = "no reachable element in the accessibility list of " + m.to;
    if (target->kind == PositionKind::kGraspApproach && sb->kind == SymbolicBody::Kind::kRobot &&
        gs.poses.count(target->object) && !graspableAt(m.body, target->object, gs.poses.at(target->object)))
      failure->ungraspable = ValidationFailure::Ungraspable{m.body, target->object, false, {}};
    if (target->kind == PositionKind::kInRegion || target->kind == PositionKind::kRelease)
      failure->roadmap_body = model_.roadmapKey(m.body);
    return out;
  }
  // Elements exist but other bodies occupy them (a box parked in front of the one to grasp, in a
  // dead-end bay): diagnosed like a blocked path, so that back-propagation moves the occupants out
  // of the corridor (which ends at the element).
  ++stats_.motion_queries;
  if (!map.shortestPathToAny(*start, all, {}, deadline, nullptr, allow)) {
    failure->reason = ValidationFailure::Reason::kNoStaticPath;
    failure->roadmap_body = model_.roadmapKey(m.body);
    failure->message = "no path in the roadmap of " + m.body + " to " + m.to;
    // The object lies where this robot's roadmap does not reach (another room): earlier put-downs
    // of it may go where it does (a hand-over), as for an object under a beam.
    if (target->kind == PositionKind::kGraspApproach && sb->kind == SymbolicBody::Kind::kRobot &&
        gs.poses.count(target->object) && gs.poses.count(m.body))
      failure->ungraspable =
          ValidationFailure::Ungraspable{m.body, target->object, true, gs.poses.at(m.body)};
    return out;
  }
  failure->reason = ValidationFailure::Reason::kBlocked;
  failure->message = m.body + " is blocked on its way to " + m.to;
  // Which bodies must go: the path that crosses the fewest of them (NAMO-style; a closed door counts
  // like a body), and the corridor it needs. Every other body is a candidate blocker at the same
  // price, so the count dominates and the length breaks ties.
  constexpr double kBlockerPenalty = 20.0;  // m of detour one blocker is worth
  const std::vector<double> penalty(others.size(), kBlockerPenalty);
  ++stats_.motion_queries;
  auto blocked = map.fewestBlockersPath(*start, all, {}, others, penalty, deadline, allow);
  if (!blocked) return out;
  if (!blocked->blockers.empty()) {
    // A sparse roadmap of open space may cross bodies where a free way exists, or cross more of them
    // than need to go: give it the minimum-removal corridor of a lattice search (once per situation:
    // mover, target, blockers where they stand) and ask again.
    std::uint64_t key =
        static_cast<std::uint64_t>(sb->body) * 0x9e3779b97f4a7c15ULL ^ std::hash<std::string>{}(m.to);
    for (auto i : blocked->blockers) {
      const auto& o = others[i];
      key = key * 1099511628211ULL ^ (static_cast<std::uint64_t>(o.body) << 40) ^
            static_cast<std::uint64_t>(std::llround(o.pose.x * 100)) * 31 ^
            static_cast<std::uint64_t>(std::llround(o.pose.y * 100));
    }
    if (corridor_searches_.insert(key).second) {
      ++stats_.corridor_searches;
      const auto corridor = map.addRemovalCorridor(*start, all, {}, others, penalty, deadline, allow);
      if (corridor.inserted > 0 && corridor.blockers == 0) {
        // The way was free, the roadmap lacked it: validate again with the new nodes.
        *next = AttemptNext::kAgain;
        return out;
      }
      if (corridor.inserted > 0) {
        if (auto again = map.fewestBlockersPath(*start, all, {}, others, penalty, deadline, allow);
            again && again->blockers.size() < blocked->blockers.size()) {
          blocked = std::move(again);
        }
      }
    }
  }
  // Only the object to be grasped is in the way of its own approach (a car-like robot whose way in
  // to the forks-under pose sweeps across it): moving it cannot help, a denser roadmap may (learning).
  if (target->kind == PositionKind::kGraspApproach && !blocked->blockers.empty()) {
    const SymbolicBody* object = binding.body(target->object);
    if (object != nullptr && std::all_of(blocked->blockers.begin(), blocked->blockers.end(),
                                         [&](auto i) { return others[i].body == object->body; })) {
      failure->reason = ValidationFailure::Reason::kNoStaticPath;
      failure->roadmap_body = model_.roadmapKey(m.body);
      failure->message =
          "no way in the roadmap of " + m.body + " to " + m.to + " that does not cross " + target->object;
      return out;
    }
  }
  failure->corridor.body = sb->body;
  const auto& w = blocked->path.waypoints;
  for (std::size_t k = 0; k < w.size(); k += 5) failure->corridor.poses.push_back(w[k]);
  if (!w.empty()) failure->corridor.poses.push_back(w.back());
  for (auto i : blocked->blockers) {
    bool named = false;
    for (const auto& [name, body] : binding.bodies()) {
      if (body.body == others[i].body) {
        failure->blockers.push_back(name);
        named = true;
      }
    }
    if (!named) failure->blocking_obstacles.push_back(others[i].body);
  }
  return out;
}

}  // namespace asymov::hybrid
