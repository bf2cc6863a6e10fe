// Plain C++ forms of the messages the ROS 2 bridge exchanges (asymov_msgs/PlanRequest, PlanResult,
// PlanProgress and the nav_msgs/Path of each robot), and how a PlanFile becomes per-robot paths.
// The DDS types (idl/ros2) stay inside the bridge.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "asymov/plan/plan_file.h"

namespace asymov::ros2 {

// asymov_msgs/PlanRequest: the three input files by contents, their names for diagnostics.
struct PlanRequestMsg {
  std::string correlation_id;
  std::string scene_yaml, scene_file_name;
  std::string domain_pddl, domain_file_name;
  std::string problem_pddl, problem_file_name;
  std::uint64_t seed = 0;   // 0 = the planner's default
  double time_limit = 0.0;  // seconds; <= 0 = the planner's default
  // Not on the wire: the requesting participant (its GUID prefix, 24 hex digits), set by the bridge
  // as a request arrives; empty when unknown.
  std::string requester;
  bool operator==(const PlanRequestMsg&) const = default;
};

// The exit_code and status of the PlanResult that says a request was taken (Ros2Bridge::publishAccepted).
inline constexpr std::int32_t kAcceptedExitCode = -1;
inline constexpr const char* kAcceptedStatus = "ACCEPTED";

// asymov_msgs/PlanProgress.
struct PlanProgressMsg {
  std::string correlation_id;
  double seconds = 0.0;
  std::uint64_t expansions = 0;
  std::uint64_t roadmap_nodes = 0;
  std::string text;
  bool operator==(const PlanProgressMsg&) const = default;
};

// One pose of a robot path: plan time t (seconds from plan start) and the planar pose; published
// as a geometry_msgs/PoseStamped (z = 0, rotation about z) stamped with t.
struct TimedPose {
  double t = 0.0, x = 0.0, y = 0.0, yaw = 0.0;
  bool operator==(const TimedPose&) const = default;
};

// nav_msgs/Path of one robot, frame kFrameId.
struct RobotPath {
  std::string robot;
  std::vector<TimedPose> poses;
  bool operator==(const RobotPath&) const = default;
};

// asymov_msgs/PlanResult.
struct PlanResultMsg {
  std::string correlation_id;
  int exit_code = 0;             // asymov/core/exit_codes.h
  std::string status;            // one line; "OK" when solved
  std::string diagnostics;       // "file:line:col: message" lines of an input error
  std::string plan_json;         // the validated plan file (docs/plan-format.md); empty when none
  std::vector<RobotPath> paths;  // one per robot of the plan
  bool operator==(const PlanResultMsg&) const = default;
};

// Each robot's path through the whole plan, robots in PlanFile::bodies order: its initial pose at
// t = 0, then the waypoints of every motion it drives (carrying or not) in time order; a robot
// that never moves gets its initial pose only. Poses at the same time as the previous one are dropped.
std::vector<RobotPath> robotPaths(const plan::PlanFile& plan);

// A PlanResultMsg for a solved request: plan_json (the plan's JSON, 2-space indent) and robotPaths.
PlanResultMsg solvedResult(const std::string& correlation_id, const plan::PlanFile& plan);

}  // namespace asymov::ros2
