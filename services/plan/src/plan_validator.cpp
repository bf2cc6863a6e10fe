// The independent plan validator: symbolic validity, sequential/concurrent execution re-simulated
// from the plan file alone, every motion re-sampled and collision-checked with the validator's own FCL
// objects, and the goals. Rules: docs/plan-format.md "Validation".
#include "asymov/plan/plan_validator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "asymov/core/diagnostics.h"
#include "asymov/plan/plan_json.h"
#include "asymov/plan/trajectory.h"
#include "fact_timeline.h"
#include "fcl_body.h"
#include "motion_limits.h"
#include "world_timeline.h"

#ifdef ASYMOV_PLAN_HAVE_SYMBOLIC
#include "asymov/symbolic/validator.h"
#include "task_checks.h"
#endif
#ifdef ASYMOV_PLAN_HAVE_SCENE
#include <filesystem>

#include "asymov/geometry/scene_loader.h"
#include "world_match.h"
#endif

namespace asymov::plan {

using geometry::angleDistance;
using geometry::distance;
using geometry::Pose2;
using internal::FclShape;

std::string ValidationReport::toString() const {
  if (valid) return "valid";
  std::string s;
  for (const auto& e : errors) s += e + "\n";
  return s;
}

namespace {

constexpr std::size_t kMaxSamplesPerMotion = 2'000'000;

std::string fmt(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string poseText(const Pose2& p) {
  return std::string("(") + fmt(p.x) + ", " + fmt(p.y) + ", " + fmt(p.yaw) + ")";
}

std::string normalizeStep(const std::string& s) {
  auto atom = internal::splitAtom(s);
  std::string out = "(";
  for (std::size_t i = 0; i < atom.size(); ++i) out += (i ? " " : "") + atom[i];
  return out + ")";
}

// A goto motion to re-sample: which robot moves, and which objects its overlap parts may touch.
struct MotionCheck {
  int action = -1;
  int robot = -1;
  const BodyMotion* motion = nullptr;
  double t0 = 0.0, t1 = 0.0;
  std::set<int> overlap_allowed;  // objects grasped right after / released right before this goto
  std::vector<double> times;      // own re-sampled times
};

struct RobotEvent {
  int action;
  std::string kind;
  int object;
};

class Checker {
 public:
  Checker(const PlanFile& plan, const ValidationOptions& options)
      : plan_(plan), options_(options), timeline_(plan), presence_(plan.obstacles.size()) {}

  ValidationReport run() {
    buildShapes();
    checkSymbolic();
    checkIpcPlan();
    presence_ = internal::trackObstaclePresence(plan_, conditional_errors_);
    for (auto& e : conditional_errors_) add(e);
    simulate();
    checkAgainstTask();
    checkPlaces();
    for (auto& check : checks_) sampleMotion(check);
    checkBodiesAtRest();
    checkFinal();
    checkWorld();
    report_.valid = report_.errors.empty();
    return std::move(report_);
  }

 private:
  void add(const std::string& message) {
    if (report_.errors.size() < options_.max_errors) {
      report_.errors.push_back(message);
    } else if (report_.errors.size() == options_.max_errors) {
      report_.errors.push_back(std::string("... more errors not shown (max_errors = ") +
                               std::to_string(options_.max_errors) + ")");
    }
  }
  std::string label(int action) const {
    const auto& a = plan_.actions[static_cast<std::size_t>(action)];
    return std::string("action ") + std::to_string(action) + " " +
           (a.pddl.empty() ? "(" + a.kind + ")" : a.pddl);
  }

  // --- shapes -----------------------------------------------------------------------------------
  void buildShapes() {
    body_shapes_.resize(plan_.bodies.size());
    for (std::size_t b = 0; b < plan_.bodies.size(); ++b) {
      const auto& body = plan_.bodies[b];
      if (body.kind != "robot" && body.kind != "object")
        add("body " + body.name + ": kind must be robot or object, got '" + body.kind + "'");
      if (body.shapes.empty()) add("body " + body.name + ": has no collision shapes");
      for (std::size_t s = 0; s < body.shapes.size(); ++s) {
        auto shape = internal::makeFclShape(body.shapes[s]);
        if (!shape.isOk())
          add("body " + body.name + " shape " + std::to_string(s) + ": " + shape.status().message());
        else
          body_shapes_[b].push_back(std::move(*shape));
      }
    }
    obstacle_shapes_.resize(plan_.obstacles.size());
    for (std::size_t o = 0; o < plan_.obstacles.size(); ++o) {
      const auto& obstacle = plan_.obstacles[o];
      for (std::size_t s = 0; s < obstacle.shapes.size(); ++s) {
        auto shape = internal::makeFclShape(obstacle.shapes[s]);
        if (!shape.isOk())
          add("obstacle " + obstacle.name + " shape " + std::to_string(s) + ": " + shape.status().message());
        else
          obstacle_shapes_[o].push_back(std::move(*shape));
      }
    }
    for (const auto& g : plan_.grasps) {
      const int r = timeline_.bodyIndex(g.robot), o = timeline_.bodyIndex(g.object);
      if (r < 0 || !timeline_.isRobot(r))
        add("grasp " + g.robot + "/" + g.object + ": " + g.robot + " is not a robot");
      if (o < 0 || timeline_.isRobot(o))
        add("grasp " + g.robot + "/" + g.object + ": " + g.object + " is not an object");
    }
  }

  // --- symbolic ---------------------------------------------------------------------------------
  void checkSymbolic() {
    if (!options_.check_symbolic) return;
    if (plan_.domain_file.empty() || plan_.problem_file.empty()) {
      add("symbolic: the plan names no domain_file/problem_file, cannot check the PDDL steps");
      return;
    }
#ifdef ASYMOV_PLAN_HAVE_SYMBOLIC
    std::vector<std::string> steps;
    for (const auto& a : plan_.actions) steps.push_back(a.pddl);
    Diagnostics diagnostics;
    auto result = symbolic::validatePlan(plan_.domain_file, plan_.problem_file, steps, diagnostics);
    for (const auto& d : diagnostics.items()) add("symbolic: " + d.toString());
    if (!result.valid && diagnostics.empty()) {
      const std::string where = result.failed_step >= 0 ? label(result.failed_step) + ": " : std::string();
      add("symbolic: " + where + result.message);
    }
#else
    add("symbolic: check requested but asymov::plan was built without asymov::symbolic");
#endif
  }

  void checkIpcPlan() {
    if (plan_.ipc_plan.empty()) return;
    std::vector<std::string> lines;
    std::istringstream in(plan_.ipc_plan);
    std::string line;
    while (std::getline(in, line)) {
      if (auto c = line.find(';'); c != std::string::npos) line.resize(c);
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      lines.push_back(normalizeStep(line));
    }
    if (lines.size() != plan_.actions.size()) {
      add(std::string("ipc_plan has ") + std::to_string(lines.size()) + " steps but the plan has " +
          std::to_string(plan_.actions.size()) + " actions");
      return;
    }
    for (std::size_t i = 0; i < lines.size(); ++i)
      if (lines[i] != normalizeStep(plan_.actions[i].pddl))
        add(std::string("ipc_plan step ") + std::to_string(i) + " " + lines[i] + " differs from " +
            label(static_cast<int>(i)));
  }

  // --- execution --------------------------------------------------------------------------------
  bool near(const Pose2& a, const Pose2& b) const {
    return distance(a, b) <= options_.pose_tolerance && angleDistance(a, b) <= options_.yaw_tolerance;
  }

  int robotNamed(const std::string& name, int action, const char* role) {
    const int r = timeline_.bodyIndex(name);
    if (r < 0 || !timeline_.isRobot(r)) {
      add(label(action) + ": " + role + " '" + name + "' is not a robot of the plan");
      return -1;
    }
    return r;
  }
  int objectNamed(const std::string& name, int action) {
    const int o = timeline_.bodyIndex(name);
    if (o < 0 || timeline_.isRobot(o)) {
      add(label(action) + ": '" + name + "' is not an object of the plan");
      return -1;
    }
    return o;
  }

  // Robot r may start something at time t (its previous action is over).
  void checkRobotFree(int r, double t, int action) {
    auto& busy = busy_until_[r];
    if (t < busy.first - options_.time_tolerance)
      add(label(action) + ": " + timeline_.body(r).name + " starts at t=" + fmt(t) +
          " before its previous action " + std::to_string(busy.second) + " ends at t=" + fmt(busy.first));
  }

  void simulate() {
    for (std::size_t i = 0; i < timeline_.numBodies(); ++i) busy_until_[static_cast<int>(i)] = {-1e300, -1};
    for (std::size_t ai = 0; ai < plan_.actions.size(); ++ai) {
      const auto& a = plan_.actions[ai];
      const int action = static_cast<int>(ai);
      if (a.index != action)
        add(label(action) + ": index is " + std::to_string(a.index) + ", expected " + std::to_string(action));
      if (!(a.end >= a.start))
        add(label(action) + ": ends (t=" + fmt(a.end) + ") before it starts (t=" + fmt(a.start) + ")");
      if (a.kind == "goto") {
        if (a.motions.empty()) add(label(action) + ": a goto without a motion");
        for (const auto& m : a.motions) simulateMotion(action, m);
      } else if (a.kind == "grasp" || a.kind == "ungrasp") {
        if (!a.motions.empty()) add(label(action) + ": only goto actions have motions");
        simulateGrasp(action, a);
      } else if (a.kind == "symbolic") {
        if (!a.motions.empty()) add(label(action) + ": only goto actions have motions");
        if (!a.robot.empty()) {
          const int r = robotNamed(a.robot, action, "acting robot");
          if (r >= 0) {
            checkRobotFree(r, a.start, action);
            busy_until_[r] = {a.end, action};
          }
        }
      } else {
        add(label(action) + ": unknown kind '" + a.kind + "' (goto, grasp, ungrasp or symbolic)");
      }
    }
    // Overlap allowances: forks may touch the object grasped by the next action of the robot or
    // released by its previous one.
    for (auto& check : checks_) {
      const auto& events = robot_events_[check.robot];
      for (std::size_t k = 0; k < events.size(); ++k) {
        if (events[k].action != check.action || events[k].kind != "goto") continue;
        if (k + 1 < events.size() && events[k + 1].kind == "grasp")
          check.overlap_allowed.insert(events[k + 1].object);
        if (k > 0 && events[k - 1].kind == "ungrasp") check.overlap_allowed.insert(events[k - 1].object);
      }
    }
  }

  void simulateMotion(int action, const BodyMotion& m) {
    const auto& a = plan_.actions[static_cast<std::size_t>(action)];
    const int r = robotNamed(m.robot, action, "moving robot");
    if (r < 0) return;
    const std::string who = timeline_.body(r).name;
    if (m.waypoints.empty()) {
      add(label(action) + ": the motion of " + who + " has no waypoints");
      return;
    }
    // The rule is the shapes' footprint inside the workspace (checked at every sample); the reference
    // point may lie outside (a body box offset from it) but never farther than the body reaches,
    // which also keeps absurd waypoints from being sampled at 2 cm steps.
    double reach = 0;
    for (const auto& shape : body_shapes_[static_cast<std::size_t>(r)]) {
      const auto fp = internal::footprintBounds(shape, Pose2{});
      reach = std::max({reach, std::hypot(fp.xmin, fp.ymin), std::hypot(fp.xmin, fp.ymax),
                        std::hypot(fp.xmax, fp.ymin), std::hypot(fp.xmax, fp.ymax)});
    }
    bool ok = true;
    for (std::size_t k = 0; k < m.waypoints.size(); ++k) {
      const auto& w = m.waypoints[k];
      if (!std::isfinite(w.t) || !std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.yaw)) {
        add(label(action) + ": waypoint " + std::to_string(k) + " of " + who + " is not finite");
        ok = false;
        break;
      }
      if (k > 0 && !(w.t > m.waypoints[k - 1].t)) {
        add(label(action) + ": waypoint times of " + who + " do not increase at waypoint " +
            std::to_string(k) + std::string(" (t=") + fmt(w.t) + " after t=" + fmt(m.waypoints[k - 1].t) +
            ")");
        ok = false;
        break;
      }
      if (!(w.x >= plan_.xmin - reach && w.x <= plan_.xmax + reach && w.y >= plan_.ymin - reach &&
            w.y <= plan_.ymax + reach)) {
        add(label(action) + ": waypoint " + std::to_string(k) + " of " + who + " at " + poseText(toPose(w)) +
            " is outside the workspace (its shapes cannot be inside)");
        ok = false;
        break;
      }
      if (w.t < a.start - options_.time_tolerance || w.t > a.end + options_.time_tolerance) {
        add(label(action) + ": waypoint " + std::to_string(k) + " of " + who + " at t=" + fmt(w.t) +
            std::string(" is outside the action's interval [") + fmt(a.start) + ", " + fmt(a.end) + "]");
        ok = false;
        break;
      }
    }
    if (!ok) return;
    internal::LimitTolerances limit_tolerances;
    limit_tolerances.relative = options_.limit_tolerance;
    for (const auto& e : internal::checkMotionLimits(timeline_.body(r), m, limit_tolerances))
      add(label(action) + ": " + e);
    const double t0 = m.waypoints.front().t, t1 = m.waypoints.back().t;
    checkRobotFree(r, t0, action);
    const Pose2 here = timeline_.poseAt(r, t0);
    const Pose2 from = toPose(m.waypoints.front());
    if (!near(here, from))
      add(label(action) + ": the motion of " + who + " starts at " + poseText(from) + " but " + who +
          " is at " + poseText(here) + " (jump of " + fmt(distance(here, from)) + " m, " +
          fmt(angleDistance(here, from)) + " rad)");
    // What the robot carries must be what it holds.
    std::set<std::string> said(m.carried.begin(), m.carried.end()), held;
    for (int o : held_[r]) held.insert(timeline_.body(o).name);
    for (const auto& c : said)
      if (!held.count(c))
        add(label(action) + ": " + who + " is said to carry " + c +
            " but does not hold it (no grasp before)");
    for (const auto& h : held)
      if (!said.count(h))
        add(label(action) + ": " + who + " holds " + h + " but the motion does not list it as carried");
    timeline_.addMotion(r, {action, &m, t0, t1});
    busy_until_[r] = {std::max(t1, a.end), action};
    robot_events_[r].push_back({action, "goto", -1});
    report_.path_length += pathLength(m.waypoints);
    MotionCheck check;
    check.action = action;
    check.robot = r;
    check.motion = &m;
    check.t0 = t0;
    check.t1 = t1;
    check.times = resampleTimes(m.waypoints, options_.max_step, options_.max_angle_step);
    checks_.push_back(std::move(check));
  }

  void simulateGrasp(int action, const PlanAction& a) {
    const int r = robotNamed(a.robot, action, "robot");
    const int o = objectNamed(a.object, action);
    if (r < 0 || o < 0) return;
    const std::string rn = timeline_.body(r).name, on = timeline_.body(o).name;
    checkRobotFree(r, a.start, action);
    busy_until_[r] = {a.end, action};
    robot_events_[r].push_back({action, a.kind, o});
    const Pose2 robot_pose = timeline_.poseAt(r, a.end);
    const Pose2 object_pose = timeline_.poseAt(o, a.end);
    if (a.kind == "grasp") {
      if (holder_.count(o)) {
        add(label(action) + ": " + on + " is already held by " + timeline_.body(holder_[o]).name);
        return;
      }
      const GraspInfo* g = plan_.grasp(rn, on);
      if (!g) {
        add(label(action) + ": the plan declares no grasp of " + on + " by " + rn);
        return;
      }
      Pose2 transform = g->object_in_robot;
      Pose2 reversed{transform.x, transform.y, geometry::normalizeAngle(transform.yaw + std::numbers::pi)};
      const Pose2 expect = robot_pose.compose(transform);
      if (!near(expect, object_pose)) {
        const Pose2 expect_rev = robot_pose.compose(reversed);
        if (g->both_ends && near(expect_rev, object_pose)) {
          transform = reversed;
        } else {
          add(label(action) + ": " + on + " is at " + poseText(object_pose) + " but " + rn + " at " +
              poseText(robot_pose) + " holds it at " + poseText(expect) +
              (g->both_ends ? std::string(" or ") + poseText(expect_rev) : std::string()) + " (off by " +
              fmt(distance(expect, object_pose)) + " m, " + fmt(angleDistance(expect, object_pose)) +
              " rad)");
        }
      }
      timeline_.addSpan(o, {a.end, r, transform});
      held_[r].insert(o);
      holder_[o] = r;
    } else {
      auto it = holder_.find(o);
      if (it == holder_.end() || it->second != r) {
        add(label(action) + ": " + rn + " puts down " + on + " but does not hold it");
        return;
      }
      timeline_.addSpan(o, {a.end, -1, object_pose});
      held_[r].erase(o);
      holder_.erase(it);
    }
  }

  // --- collision sampling -----------------------------------------------------------------------
  void sampleMotion(const MotionCheck& check) {
    if (check.times.size() > kMaxSamplesPerMotion) {
      add(label(check.action) + ": motion too long to check (" + std::to_string(check.times.size()) +
          " samples)");
      return;
    }
    // Common time grid with every other robot moving at the same time. The times of the other
    // motions only check against what moves then: against the static world and bodies at rest, a
    // motion is checked at its own samples whether or not another robot moves meanwhile (else a
    // concurrent schedule would be held to a finer resolution than the same motion alone).
    const std::vector<double>& own = check.times;  // increasing (checked in simulateMotion)
    std::vector<double> times = check.times;
    for (const auto& other : checks_) {
      if (other.robot == check.robot || other.t1 < check.t0 || other.t0 > check.t1) continue;
      if (other.times.size() > kMaxSamplesPerMotion) continue;
      for (double t : other.times)
        if (t >= check.t0 && t <= check.t1) times.push_back(t);
    }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    std::set<std::string> reported;
    for (double t : times) {
      ++report_.samples_checked;
      checkSample(check, t, reported, std::binary_search(own.begin(), own.end(), t));
      if (report_.errors.size() > options_.max_errors) return;
    }
  }

  std::string partOf(int body, const FclShape& s) const {
    return timeline_.body(body).name + (s.shape.part.empty() ? std::string() : "[" + s.shape.part + "]");
  }

  // Reports the first contact of each moving body (robot or carried object) with each other thing.
  void collision(const MotionCheck& check, double t, const Pose2& robot_pose, int owner,
                 const std::string& other, const std::string& detail, std::set<std::string>& reported) {
    if (!reported.insert(std::to_string(owner) + "|" + other).second) return;
    const std::string moving =
        check.motion->body.empty() ? timeline_.body(check.robot).name : check.motion->body;
    add(label(check.action) + ": " + moving + " collides with " + other + " at t=" + fmt(t, 2) + " (" +
        detail + "; " + timeline_.body(check.robot).name + " at " + poseText(robot_pose) + ")");
  }

  // own: t is a sample of this motion (else of another robot's motion at the same time: only
  // bodies moving at t are checked).
  void checkSample(const MotionCheck& check, double t, std::set<std::string>& reported, bool own) {
    const Pose2 robot_pose = poseAt(check.motion->waypoints, t);
    // The moving composed body: the robot and what it carries at this time.
    std::vector<std::pair<int, Pose2>> moving{{check.robot, robot_pose}};
    std::vector<bool> is_moving(timeline_.numBodies(), false);
    is_moving[static_cast<std::size_t>(check.robot)] = true;
    for (int o : carriedBy(check.robot, t)) {
      moving.emplace_back(o, timeline_.poseAt(o, t));
      is_moving[static_cast<std::size_t>(o)] = true;
    }
    for (const auto& [b, pose] : moving) {
      if (!own) break;
      for (const auto& s : body_shapes_[static_cast<std::size_t>(b)]) {
        const auto fp = internal::footprintBounds(s, pose);
        if (fp.xmin < plan_.xmin || fp.xmax > plan_.xmax || fp.ymin < plan_.ymin || fp.ymax > plan_.ymax)
          collision(check, t, robot_pose, b, "the workspace bounds",
                    partOf(b, s) + " leaves [" + fmt(plan_.xmin, 2) + ", " + fmt(plan_.xmax, 2) + "] x [" +
                        fmt(plan_.ymin, 2) + ", " + fmt(plan_.ymax, 2) + "]",
                    reported);
        for (std::size_t o = 0; o < obstacle_shapes_.size(); ++o) {
          if (!presence_.presentAt(o, t)) continue;
          for (const auto& os : obstacle_shapes_[o]) {
            ++report_.pair_checks;
            if (internal::shapesCollide(s, pose, os, Pose2{}))
              collision(check, t, robot_pose, b, "obstacle " + plan_.obstacles[o].name, partOf(b, s),
                        reported);
          }
        }
      }
    }
    // Every other body where it is at time t.
    for (std::size_t q = 0; q < timeline_.numBodies(); ++q) {
      if (is_moving[q]) continue;
      const int qi = static_cast<int>(q);
      if (!own && !timeline_.movingAt(qi, t)) continue;
      const Pose2 qpose = timeline_.poseAt(qi, t);
      const GraspInfo* g = check.overlap_allowed.count(qi)
                               ? plan_.grasp(timeline_.body(check.robot).name, timeline_.body(qi).name)
                               : nullptr;
      for (const auto& [b, pose] : moving) {
        for (const auto& s : body_shapes_[static_cast<std::size_t>(b)]) {
          if (g && b == check.robot &&
              std::find(g->overlap_parts.begin(), g->overlap_parts.end(), s.shape.part) !=
                  g->overlap_parts.end())
            continue;  // forks sliding under the pallet they take or just put down
          for (const auto& qs : body_shapes_[q]) {
            ++report_.pair_checks;
            if (internal::shapesCollide(s, pose, qs, qpose))
              collision(check, t, robot_pose, b, timeline_.body(qi).name,
                        partOf(b, s) + " vs " + partOf(qi, qs), reported);
          }
        }
      }
    }
  }

  std::vector<int> carriedBy(int robot, double t) const {
    std::vector<int> out;
    for (std::size_t o = 0; o < timeline_.numBodies(); ++o)
      if (timeline_.carrierAt(static_cast<int>(o), t) == robot) out.push_back(static_cast<int>(o));
    return out;
  }

  // --- against the ground task: kinds, places of symbolic actions, causal order ------------------
#ifdef ASYMOV_PLAN_HAVE_SYMBOLIC
  // The plan's ground task, loaded once (nullptr when it cannot be: the symbolic check says why).
  const symbolic::GroundTask* task() {
    if (!task_loaded_) {
      task_loaded_ = true;
      if (!plan_.domain_file.empty() && !plan_.problem_file.empty()) {
        Diagnostics diagnostics;
        auto task = symbolic::loadTask(plan_.domain_file, plan_.problem_file, diagnostics);
        if (task.isOk()) task_ = *task;
      }
    }
    return task_.get();
  }
#endif

  void checkAgainstTask() {
    if (!options_.check_symbolic) return;
#ifdef ASYMOV_PLAN_HAVE_SYMBOLIC
    const symbolic::GroundTask* gt = task();
    if (gt == nullptr) return;
    const auto steps = internal::groundPlanSteps(plan_, *gt);
    const internal::ErrorSink sink = [this](const std::string& e) { add(e); };
    internal::checkActionKinds(plan_, *gt, steps, sink);
    internal::checkSymbolicPlaceNames(plan_, *gt, steps, sink);
    internal::checkCausalOrder(plan_, *gt, steps, options_.time_tolerance, sink);
#endif
  }

  // A symbolic action's robot is inside each of its places and at rest for the whole action.
  void checkPlaces() {
    for (std::size_t ai = 0; ai < plan_.actions.size(); ++ai) {
      const auto& a = plan_.actions[ai];
      const int action = static_cast<int>(ai);
      if (a.places.empty()) continue;
      const int r = timeline_.bodyIndex(a.robot);
      if (r < 0 || !timeline_.isRobot(r)) continue;  // reported by simulate()
      const std::string who = timeline_.body(r).name;
      for (const auto& m : timeline_.motions(r)) {
        if (m.t0 < a.end - options_.time_tolerance && m.t1 > a.start + options_.time_tolerance) {
          add(label(action) + ": " + who + " must be at rest during [t=" + fmt(a.start) + ", " + fmt(a.end) +
              "] but moves from t=" + fmt(m.t0) + " to t=" + fmt(m.t1) + " (" + label(m.action) + ")");
          break;
        }
      }
      for (const auto& place : a.places) {
        for (double t : {a.start, a.end}) {
          const Pose2 at = timeline_.poseAt(r, t);
          const double dx = std::max({place.xmin - at.x, 0.0, at.x - place.xmax});
          const double dy = std::max({place.ymin - at.y, 0.0, at.y - place.ymax});
          const double off = std::hypot(dx, dy);
          if (off > options_.pose_tolerance) {
            add(label(action) + ": " + who + " is at " + poseText(at) + " at t=" + fmt(t) + ", " + fmt(off) +
                " m outside region " + place.region + " [" + fmt(place.xmin) + ", " + fmt(place.xmax) +
                "] x [" + fmt(place.ymin) + ", " + fmt(place.ymax) + "] of its place " + place.position);
            break;
          }
        }
      }
    }
  }

  // --- bodies at rest ---------------------------------------------------------------------------
  // May robot r's overlap parts touch object o while both rest at time t? Right after r's approach
  // to grasp o (until the grasp), and right after r put o down (until r moves on).
  bool restingOverlapAllowed(int r, int o, double t) const {
    auto it = robot_events_.find(r);
    if (it == robot_events_.end()) return false;
    const auto& events = it->second;
    for (std::size_t k = events.size(); k-- > 0;) {
      if (plan_.actions[static_cast<std::size_t>(events[k].action)].end > t + options_.time_tolerance)
        continue;
      if (events[k].kind == "ungrasp" || events[k].kind == "grasp") return events[k].object == o;
      return events[k].kind == "goto" && k + 1 < events.size() && events[k + 1].kind == "grasp" &&
             events[k + 1].object == o;
    }
    return false;
  }

  // Every body not moving at the plan's event times (its start, every action's start and end) is
  // checked against the workspace bounds, the obstacles present then and every other resting body.
  void checkBodiesAtRest() {
    std::set<double> times{0.0};
    for (const auto& a : plan_.actions) {
      if (std::isfinite(a.start)) times.insert(a.start);
      if (std::isfinite(a.end)) times.insert(a.end);
    }
    std::set<std::string> reported;
    // A body resting where it was already checked (the same obstacles present), or a pair resting
    // as already checked, is not checked again: a long plan costs its changes, not its length.
    std::set<std::vector<double>> checked;
    const std::size_t n = timeline_.numBodies();
    for (double t : times) {
      std::vector<double> presence;
      for (std::size_t o = 0; o < obstacle_shapes_.size(); ++o) presence.push_back(presence_.presentAt(o, t));
      std::vector<int> resting;
      std::vector<Pose2> poses;
      for (std::size_t b = 0; b < n; ++b) {
        if (timeline_.movingAt(static_cast<int>(b), t)) continue;
        resting.push_back(static_cast<int>(b));
        poses.push_back(timeline_.poseAt(static_cast<int>(b), t));
      }
      auto report = [&](int b, const Pose2& pose, const std::string& other, const std::string& detail) {
        if (!reported.insert(std::to_string(b) + "|" + other).second) return;
        add("at rest: " + timeline_.body(b).name + " collides with " + other + " at t=" + fmt(t, 2) + " (" +
            detail + "; " + timeline_.body(b).name + " at " + poseText(pose) + ")");
      };
      for (std::size_t i = 0; i < resting.size(); ++i) {
        const int b = resting[i];
        const Pose2& pose = poses[i];
        std::vector<double> key{-1.0, static_cast<double>(b), pose.x, pose.y, pose.yaw};
        key.insert(key.end(), presence.begin(), presence.end());
        const bool fresh = checked.insert(key).second;
        for (const auto& s : body_shapes_[static_cast<std::size_t>(b)]) {
          if (!fresh) break;
          const auto fp = internal::footprintBounds(s, pose);
          if (fp.xmin < plan_.xmin || fp.xmax > plan_.xmax || fp.ymin < plan_.ymin || fp.ymax > plan_.ymax)
            report(b, pose, "the workspace bounds", partOf(b, s) + " outside the workspace");
          for (std::size_t o = 0; o < obstacle_shapes_.size(); ++o) {
            if (!presence_.presentAt(o, t)) continue;
            for (const auto& os : obstacle_shapes_[o]) {
              ++report_.pair_checks;
              if (internal::shapesCollide(s, pose, os, Pose2{}))
                report(b, pose, "obstacle " + plan_.obstacles[o].name, partOf(b, s));
            }
          }
        }
        for (std::size_t j = i + 1; j < resting.size(); ++j) {
          const int q = resting[j];
          if (timeline_.carrierAt(q, t) == b || timeline_.carrierAt(b, t) == q) continue;  // held
          const int rb = timeline_.isRobot(b) ? b : q, ob = timeline_.isRobot(b) ? q : b;
          const GraspInfo* g =
              timeline_.isRobot(b) != timeline_.isRobot(q) && restingOverlapAllowed(rb, ob, t)
                  ? plan_.grasp(timeline_.body(rb).name, timeline_.body(ob).name)
                  : nullptr;
          if (!checked
                   .insert({static_cast<double>(b), static_cast<double>(q), pose.x, pose.y, pose.yaw,
                            poses[j].x, poses[j].y, poses[j].yaw, g ? 1.0 : 0.0})
                   .second)
            continue;
          for (const auto& sb : body_shapes_[static_cast<std::size_t>(b)]) {
            for (const auto& sq : body_shapes_[static_cast<std::size_t>(q)]) {
              const auto& robot_shape = rb == b ? sb : sq;
              if (g && std::find(g->overlap_parts.begin(), g->overlap_parts.end(), robot_shape.shape.part) !=
                           g->overlap_parts.end())
                continue;  // forks under the pallet just approached or just put down
              ++report_.pair_checks;
              if (internal::shapesCollide(sb, pose, sq, poses[j]))
                report(b, pose, timeline_.body(q).name, partOf(b, sb) + " vs " + partOf(q, sq));
            }
          }
        }
      }
      if (report_.errors.size() > options_.max_errors) return;
    }
  }

  // --- the world of the plan against its scene and problem ----------------------------------------
  void checkWorld() {
#ifdef ASYMOV_PLAN_HAVE_SCENE
    if (options_.self_contained || plan_.scene_file.empty()) return;
    std::error_code ec;
    if (!std::filesystem::exists(plan_.scene_file, ec)) return;     // a plan moved to another machine
    if (!std::filesystem::is_regular_file(plan_.scene_file, ec)) {  // a FIFO or /dev/zero would not end
      add("world: the scene " + plan_.scene_file + " is not a regular file");
      return;
    }
    Diagnostics diagnostics;
    auto scene = geometry::loadScene(plan_.scene_file, diagnostics);
    if (!scene.isOk()) {
      add("world: cannot load the scene " + plan_.scene_file +
          " to compare the plan with: " + diagnostics.toString());
      return;
    }
    std::vector<internal::GoalFact> goals;
    bool have_goals = false;
#ifdef ASYMOV_PLAN_HAVE_SYMBOLIC
    if (const symbolic::GroundTask* gt = task()) {
      have_goals = true;
      std::map<std::string, std::vector<std::string>> specific;
      for (const auto& f : gt->staticFacts())
        if (f.predicate == "is-specific-pos" && f.args.size() == 2) specific[f.args[0]].push_back(f.args[1]);
      for (auto id : gt->goalFacts()) {
        const auto& f = gt->facts()[static_cast<std::size_t>(id)];
        if (f.predicate != "on" || f.args.size() != 2) continue;
        for (const auto& kind : specific[f.args[1]]) {
          if (kind == "init" || kind == "initial")
            goals.push_back({f.args[0], f.args[1], ""});
          else if (scene->region(kind) != nullptr)
            goals.push_back({f.args[0], f.args[1], kind});
        }
      }
    }
#endif
    for (const auto& e : internal::compareWorld(plan_, *scene, have_goals ? &goals : nullptr, 1e-6,
                                                options_.pose_tolerance, options_.yaw_tolerance))
      add(e);
#endif
  }

  // --- final state ------------------------------------------------------------------------------
  void checkFinal() {
    constexpr double kEnd = 1e300;
    for (std::size_t b = 0; b < timeline_.numBodies(); ++b) {
      const Pose2 at = timeline_.poseAt(static_cast<int>(b), kEnd);
      const auto& body = timeline_.body(static_cast<int>(b));
      if (!near(at, body.final_pose))
        add("final: " + body.name + " ends at " + poseText(at) + " but its final pose says " +
            poseText(body.final_pose));
    }
    for (const auto& goal : plan_.goals) {
      const int b = timeline_.bodyIndex(goal.body);
      if (b < 0) {
        add("goal: unknown body '" + goal.body + "'");
        continue;
      }
      const Pose2 at = timeline_.poseAt(b, kEnd);
      for (const auto& s : body_shapes_[static_cast<std::size_t>(b)]) {
        const auto fp = internal::footprintBounds(s, at);
        if (fp.xmin < goal.xmin || fp.xmax > goal.xmax || fp.ymin < goal.ymin || fp.ymax > goal.ymax) {
          add("goal not met: the footprint of " + goal.body + " [" + fmt(fp.xmin) + ", " + fmt(fp.xmax) +
              "] x [" + fmt(fp.ymin) + ", " + fmt(fp.ymax) + "] is not inside the goal region [" +
              fmt(goal.xmin) + ", " + fmt(goal.xmax) + "] x [" + fmt(goal.ymin) + ", " + fmt(goal.ymax) +
              "]");
          break;
        }
      }
    }
    for (const auto& goal : plan_.goal_poses) {
      const int b = timeline_.bodyIndex(goal.body);
      if (b < 0) {
        add("goal: unknown body '" + goal.body + "'");
        continue;
      }
      const Pose2 at = timeline_.poseAt(b, kEnd);
      if (distance(at, goal.pose) > goal.position_tolerance ||
          (goal.yaw_tolerance >= 0 && angleDistance(at, goal.pose) > goal.yaw_tolerance))
        add("goal not met: " + goal.body + " ends at " + poseText(at) + ", not within " +
            fmt(goal.position_tolerance) + std::string(" m") +
            (goal.yaw_tolerance >= 0 ? std::string(" / ") + fmt(goal.yaw_tolerance) + " rad"
                                     : std::string()) +
            " of " + poseText(goal.pose));
    }
  }

  const PlanFile& plan_;
  const ValidationOptions& options_;
  ValidationReport report_;
  internal::WorldTimeline timeline_;
  internal::ObstaclePresence presence_;
  std::vector<std::string> conditional_errors_;
  std::vector<std::vector<FclShape>> body_shapes_, obstacle_shapes_;
  std::vector<MotionCheck> checks_;
  std::map<int, std::pair<double, int>> busy_until_;  // robot -> (time, action)
  std::map<int, std::vector<RobotEvent>> robot_events_;
  std::map<int, std::set<int>> held_;  // robot -> objects
  std::map<int, int> holder_;          // object -> robot
#ifdef ASYMOV_PLAN_HAVE_SYMBOLIC
  bool task_loaded_ = false;
  std::shared_ptr<const symbolic::GroundTask> task_;
#endif
};

}  // namespace

StatusOr<ValidationReport> validatePlanFile(const std::string& path, const ValidationOptions& options,
                                            Diagnostics& diagnostics) {
  auto plan = readPlanJson(path, diagnostics);
  if (!plan.isOk()) return plan.status();
  return validatePlan(*plan, options);
}

bool symbolicChecksAvailable() {
#ifdef ASYMOV_PLAN_HAVE_SYMBOLIC
  return true;
#else
  return false;
#endif
}

bool sceneChecksAvailable() {
#ifdef ASYMOV_PLAN_HAVE_SCENE
  return true;
#else
  return false;
#endif
}

ValidationReport validatePlan(const PlanFile& plan, const ValidationOptions& options) {
  if (options.scene_file.empty() && options.domain_file.empty() && options.problem_file.empty()) {
    Checker checker(plan, options);
    return checker.run();
  }
  PlanFile with_inputs = plan;
  if (!options.scene_file.empty()) with_inputs.scene_file = options.scene_file;
  if (!options.domain_file.empty()) with_inputs.domain_file = options.domain_file;
  if (!options.problem_file.empty()) with_inputs.problem_file = options.problem_file;
  Checker checker(with_inputs, options);
  return checker.run();
}

}  // namespace asymov::plan
