// The plan's world against its scene and problem.
#include "world_match.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "asymov/plan/plan_builder.h"
#include "number_text.h"

namespace asymov::plan::internal {

namespace {

std::string canonical(const std::string& file) {
  if (file.empty()) return file;
  std::error_code ec;
  auto p = std::filesystem::weakly_canonical(file, ec);
  return ec ? file : p.string();
}

class Comparer {
 public:
  Comparer(const PlanFile& plan, const geometry::Scene& scene, double tol, double pose_tol, double yaw_tol)
      : plan_(plan),
        scene_(scene),
        expected_(planSkeleton(scene)),
        tol_(tol),
        pose_tol_(pose_tol),
        yaw_tol_(yaw_tol) {
    where_ = " (scene " + (scene.file.empty() ? std::string("<scene>") : scene.file) + ")";
  }

  std::vector<std::string> run(const std::vector<GoalFact>* goal_facts) {
    if (!same(plan_.xmin, expected_.xmin) || !same(plan_.xmax, expected_.xmax) ||
        !same(plan_.ymin, expected_.ymin) || !same(plan_.ymax, expected_.ymax))
      add("workspace [" + num(plan_.xmin) + ", " + num(plan_.xmax) + "] x [" + num(plan_.ymin) + ", " +
          num(plan_.ymax) + "] differs from the scene's [" + num(expected_.xmin) + ", " +
          num(expected_.xmax) + "] x [" + num(expected_.ymin) + ", " + num(expected_.ymax) + "]");
    obstacles();
    bodies();
    grasps();
    places();
    if (goal_facts != nullptr) goals(*goal_facts);
    return std::move(errors_);
  }

 private:
  void add(const std::string& what) { errors_.push_back("world: " + what + where_); }
  bool same(double a, double b) const { return std::abs(a - b) <= tol_; }
  bool samePose(const geometry::Pose2& a, const geometry::Pose2& b) const {
    return same(a.x, b.x) && same(a.y, b.y) && std::abs(geometry::normalizeAngle(a.yaw - b.yaw)) <= tol_;
  }
  bool sameShape(const geometry::Shape& a, const geometry::Shape& b) const {
    if (a.kind != b.kind || a.part != b.part) return false;
    if (!same(a.offset.x, b.offset.x) || !same(a.offset.y, b.offset.y) || !same(a.offset.z, b.offset.z) ||
        std::abs(geometry::normalizeAngle(a.offset.yaw - b.offset.yaw)) > tol_)
      return false;
    switch (a.kind) {
      case geometry::Shape::Kind::kBox:
        return same(a.size_x, b.size_x) && same(a.size_y, b.size_y) && same(a.size_z, b.size_z);
      case geometry::Shape::Kind::kCylinder:
        return same(a.size_x, b.size_x) && same(a.size_z, b.size_z);
      case geometry::Shape::Kind::kSphere:
        return same(a.size_x, b.size_x);
      case geometry::Shape::Kind::kMesh:
      case geometry::Shape::Kind::kOcTree:
        return canonical(a.file) == canonical(b.file);
    }
    return false;
  }
  bool sameShapes(const std::vector<geometry::Shape>& a, const std::vector<geometry::Shape>& b) const {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!sameShape(a[i], b[i])) return false;
    return true;
  }

  void obstacles() {
    std::map<std::string, const ObstacleInfo*> mine;
    for (const auto& o : plan_.obstacles) mine[o.name] = &o;
    for (const auto& e : expected_.obstacles) {
      auto it = mine.find(e.name);
      if (it == mine.end()) {
        add("obstacle " + e.name + " of the scene is missing from the plan");
        continue;
      }
      if (!sameShapes(it->second->shapes, e.shapes))
        add("obstacle " + e.name + ": its shapes differ from the scene's");
      if (it->second->absent_when != e.absent_when)
        add("obstacle " + e.name + ": absent_when '" + it->second->absent_when +
            "' differs from the scene's '" + e.absent_when + "'");
      mine.erase(it);
    }
    for (const auto& [name, o] : mine) add("obstacle " + name + " of the plan is not in the scene");
  }

  void bodies() {
    std::map<std::string, const BodyInfo*> mine;
    for (const auto& b : plan_.bodies) mine[b.name] = &b;
    for (const auto& e : expected_.bodies) {
      auto it = mine.find(e.name);
      if (it == mine.end()) {
        add(e.kind + " " + e.name + " of the scene is missing from the plan");
        continue;
      }
      const BodyInfo& b = *it->second;
      mine.erase(it);
      if (b.kind != e.kind) {
        add("body " + e.name + " is a " + b.kind + " in the plan but a " + e.kind + " in the scene");
        continue;
      }
      if (!sameShapes(b.shapes, e.shapes))
        add(e.kind + " " + e.name + ": its shapes differ from the scene's");
      if (!samePose(b.initial, e.initial))
        add(e.kind + " " + e.name + ": initial pose (" + num(b.initial.x) + ", " + num(b.initial.y) + ", " +
            num(b.initial.yaw) + ") differs from the scene's (" + num(e.initial.x) + ", " + num(e.initial.y) +
            ", " + num(e.initial.yaw) + ")");
      if (e.kind != "robot" || (plan_.version < 2 && b.max_speed <= 0)) continue;  // version 1: no limits
      if (!same(b.max_speed, e.max_speed))
        add("robot " + e.name + ": max_speed " + num(b.max_speed) + " differs from the scene's " +
            num(e.max_speed));
      if (!same(b.max_yaw_rate, e.max_yaw_rate))
        add("robot " + e.name + ": max_yaw_rate " + num(b.max_yaw_rate) + " differs from the scene's " +
            num(e.max_yaw_rate));
      if (b.steering != e.steering)
        add("robot " + e.name + ": steering '" + b.steering + "' differs from the scene's '" + e.steering +
            "'");
      else if (!same(b.turning_radius, e.turning_radius))
        add("robot " + e.name + ": turning_radius " + num(b.turning_radius) + " differs from the scene's " +
            num(e.turning_radius));
    }
    for (const auto& [name, b] : mine) add("body " + name + " of the plan is not in the scene");
  }

  void grasps() {
    std::map<std::pair<std::string, std::string>, const GraspInfo*> mine;
    for (const auto& g : plan_.grasps) mine[{g.robot, g.object}] = &g;
    for (const auto& e : expected_.grasps) {
      auto it = mine.find({e.robot, e.object});
      const std::string name = "grasp " + e.robot + "/" + e.object;
      if (it == mine.end()) {
        add(name + " of the scene is missing from the plan");
        continue;
      }
      const GraspInfo& g = *it->second;
      mine.erase(it);
      if (!samePose(g.object_in_robot, e.object_in_robot))
        add(name + ": object_in_robot differs from the scene's");
      if (g.both_ends != e.both_ends) add(name + ": both_ends differs from the scene's");
      if (g.overlap_parts != e.overlap_parts) add(name + ": overlap_parts differ from the scene's");
    }
    for (const auto& [key, g] : mine)
      add("grasp " + key.first + "/" + key.second + " of the plan is not in the scene");
  }

  void places() {
    for (const auto& a : plan_.actions) {
      for (const auto& p : a.places) {
        const geometry::Region* r = scene_.region(p.region);
        const std::string name =
            "action " + std::to_string(a.index) + " place " + p.position + ": region " + p.region;
        if (r == nullptr) {
          add(name + " is not a region of the scene");
        } else if (!same(p.xmin, r->xmin) || !same(p.xmax, r->xmax) || !same(p.ymin, r->ymin) ||
                   !same(p.ymax, r->ymax)) {
          add(name + " [" + num(p.xmin) + ", " + num(p.xmax) + "] x [" + num(p.ymin) + ", " + num(p.ymax) +
              "] differs from the scene's [" + num(r->xmin) + ", " + num(r->xmax) + "] x [" + num(r->ymin) +
              ", " + num(r->ymax) + "]");
        }
      }
    }
  }

  void goals(const std::vector<GoalFact>& facts) {
    std::set<std::size_t> matched_regions, matched_poses;
    for (const auto& f : facts) {
      const BodyInfo* body = expected_.body(f.body);
      if (body == nullptr) continue;  // a composition's or unknown body's position: no geometric goal
      if (!f.region.empty()) {
        const geometry::Region* r = scene_.region(f.region);
        if (r == nullptr || body->kind != "object") continue;
        bool found = false;
        for (std::size_t i = 0; i < plan_.goals.size(); ++i) {
          const auto& g = plan_.goals[i];
          if (g.body == f.body && same(g.xmin, r->xmin) && same(g.xmax, r->xmax) && same(g.ymin, r->ymin) &&
              same(g.ymax, r->ymax)) {
            found = true;
            matched_regions.insert(i);
          }
        }
        if (!found)
          add("the problem's goal (on " + f.body + " " + f.position + ") asks " + f.body + " inside region " +
              f.region + " but the plan has no such goal region");
      } else {
        bool found = false;
        for (std::size_t i = 0; i < plan_.goal_poses.size(); ++i) {
          const auto& g = plan_.goal_poses[i];
          if (g.body == f.body && samePose(g.pose, body->initial)) {
            found = true;
            matched_poses.insert(i);
            if (g.position_tolerance > pose_tol_ * (1 + 1e-9) || g.yaw_tolerance < 0 ||
                g.yaw_tolerance > yaw_tol_ * (1 + 1e-9))
              add("goal pose of " + g.body + " allows " + num(g.position_tolerance) + " m / " +
                  (g.yaw_tolerance < 0 ? std::string("any yaw") : num(g.yaw_tolerance) + " rad") +
                  " around its initial pose, looser than the problem's (on " + f.body + " " + f.position +
                  ") (" + num(pose_tol_) + " m / " + num(yaw_tol_) + " rad)");
          }
        }
        if (!found)
          add("the problem's goal (on " + f.body + " " + f.position + ") asks " + f.body +
              " back at its initial pose but the plan has no such goal pose");
      }
    }
    for (std::size_t i = 0; i < plan_.goals.size(); ++i)
      if (!matched_regions.count(i))
        add("goal region of " + plan_.goals[i].body + " is not a goal of the problem");
    for (std::size_t i = 0; i < plan_.goal_poses.size(); ++i)
      if (!matched_poses.count(i))
        add("goal pose of " + plan_.goal_poses[i].body + " is not a goal of the problem");
  }

  const PlanFile& plan_;
  const geometry::Scene& scene_;
  const PlanFile expected_;
  double tol_, pose_tol_, yaw_tol_;
  std::string where_;
  std::vector<std::string> errors_;
};

}  // namespace

std::vector<std::string> compareWorld(const PlanFile& plan, const geometry::Scene& scene,
                                      const std::vector<GoalFact>* goal_facts, double tolerance,
                                      double pose_tolerance, double yaw_tolerance) {
  return Comparer(plan, scene, tolerance, pose_tolerance, yaw_tolerance).run(goal_facts);
}

}  // namespace asymov::plan::internal
