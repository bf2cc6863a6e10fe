// The plan model: what the hybrid search produces and what `asymov validate` re-checks. A PlanFile is
// self-contained: bodies with their collision shapes, static obstacles, grasps, goals, and per action
// the ground PDDL action, its time interval and the timed waypoints of every moving body.
// JSON form: docs/plan-format.md (plan_json.h reads and writes it).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "asymov/geometry/pose2.h"
#include "asymov/geometry/shape.h"

namespace asymov::plan {

// Version 2 added robots' motion limits (max_speed, max_yaw_rate, steering, turning_radius) and the
// robot and places of symbolic actions; version-1 files are still read (their limits are then
// unknown and not checked).
inline constexpr int kPlanFormatVersion = 2;
inline constexpr int kOldestPlanFormatVersion = 1;

// One timed configuration of a robot reference point. `t` is absolute plan time in seconds (0 = plan
// start); x, y in metres (world frame), yaw in radians.
struct Waypoint {
  double t = 0.0, x = 0.0, y = 0.0, yaw = 0.0;
  bool operator==(const Waypoint&) const = default;
};

// The motion of one (possibly composed) body during a goto. Waypoints are poses of `robot`'s reference
// point; each carried object follows at the grasp transform fixed by its grasp action.
struct BodyMotion {
  std::string body;                  // label of the moving body: "f1", or the composed body "f2-bb"
  std::string robot;                 // the robot that moves
  std::vector<std::string> carried;  // objects the robot carries during this motion (held since a grasp)
  std::vector<Waypoint> waypoints;   // times strictly increasing, inside [action.start, action.end]
  bool operator==(const BodyMotion&) const = default;
};

// Where a symbolic action happens: a parameter of its ground action that is a specific position
// (is-specific-pos POSITION REGION) and that region's rectangle; the acting robot's reference point
// stays inside it, at rest, for the whole action.
struct ActionPlace {
  std::string position, region;
  double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;
  bool operator==(const ActionPlace&) const = default;
};

// One step of the plan, in plan order (index = position in PlanFile::actions, 0-based).
struct PlanAction {
  int index = 0;
  std::string pddl;                      // the ground action, e.g. "(goto f1 p_init_f1 p_ti_ta_fb_f1 ti)"
  std::string kind;                      // "goto" | "grasp" | "ungrasp" | "symbolic"
  double start = 0.0, end = 0.0;         // seconds; grasp/ungrasp take effect at `end`
  std::vector<BodyMotion> motions;       // goto: exactly one; others: none
  std::string robot, object;             // grasp/ungrasp: who takes/puts down what; symbolic: robot only
  std::vector<ActionPlace> places = {};  // symbolic: where the robot does it (may be empty)
  bool operator==(const PlanAction&) const = default;
};

// A robot or object with its collision shapes (body frame) and its initial and final configurations.
struct BodyInfo {
  std::string name;
  std::string kind;  // "robot" | "object"
  std::vector<geometry::Shape> shapes;
  geometry::Pose2 initial, final_pose;
  // Robots (format version 2): speed limits and steering model of the base; 0 / empty = unknown (a
  // version-1 file), not checked. steering: "holonomic" or "reeds_shepp" (car-like, turning_radius).
  double max_speed = 0.0, max_yaw_rate = 0.0;
  std::string steering = {};
  double turning_radius = 0.0;
  bool operator==(const BodyInfo&) const = default;
};

// A grasp the scene allows: object pose in the robot frame; `both_ends`: also object_in_robot with
// yaw + pi (a box taken from its other end); `overlap_parts`: robot shape parts (Shape::part) that may
// overlap the object right before grasping it and right after putting it down.
struct GraspInfo {
  std::string robot, object;
  geometry::Pose2 object_in_robot;
  bool both_ends = false;
  std::vector<std::string> overlap_parts;
  bool operator==(const GraspInfo&) const = default;
};

// A static obstacle, shapes in the world frame. `absent_when`: a ground fact such as "(door-open d1)";
// the obstacle is there only while that fact is false. Empty = always there.
struct ObstacleInfo {
  std::string name;
  std::vector<geometry::Shape> shapes;
  std::string absent_when;
  bool operator==(const ObstacleInfo&) const = default;
};

// Goal: the body's footprint (xy footprint of all its shapes) must lie inside this rectangle at the end.
struct GoalRegion {
  std::string body;
  double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;
  bool operator==(const GoalRegion&) const = default;
};

// Goal: the body must end within `position_tolerance` metres of `pose` and, when yaw_tolerance >= 0,
// within yaw_tolerance radians of its yaw (B2's "F1 back near its start", B4's "boxes back in place").
struct GoalPose {
  std::string body;
  geometry::Pose2 pose;
  double position_tolerance = 0.0;
  double yaw_tolerance = -1.0;
  bool operator==(const GoalPose&) const = default;
};

struct PlanFile {
  int version = kPlanFormatVersion;
  // Inputs the plan was made from. readPlanJson resolves relative paths against the plan file's folder.
  std::string scene_file, domain_file, problem_file;
  double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;  // workspace bounds
  std::vector<ObstacleInfo> obstacles;
  std::vector<BodyInfo> bodies;
  std::vector<GraspInfo> grasps;
  std::vector<PlanAction> actions;
  std::vector<GoalRegion> goals;
  std::vector<GoalPose> goal_poses;
  std::string ipc_plan;  // the symbolic plan in IPC format, "(act a b)" per line
  nlohmann::json statistics = nlohmann::json::object();  // free-form figures from the planner

  const BodyInfo* body(std::string_view name) const;
  const GraspInfo* grasp(std::string_view robot, std::string_view object) const;
  // Latest end time over all actions (0 for an empty plan).
  double makespan() const;
  bool operator==(const PlanFile&) const = default;
};

}  // namespace asymov::plan
