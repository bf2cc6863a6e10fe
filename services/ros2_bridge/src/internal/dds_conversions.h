// Conversions between the bridge's plain structs (messages.h) and the generated ROS 2 DDS types.
#pragma once

#include <asymov_msgs/action/Plan_Goal.h>
#include <asymov_msgs/action/Plan_Result.h>
#include <asymov_msgs/msg/PlanProgress.h>
#include <asymov_msgs/msg/PlanRequest.h>
#include <asymov_msgs/msg/PlanResult.h>
#include <builtin_interfaces/msg/Time.h>
#include <geometry_msgs/msg/Pose.h>
#include <nav_msgs/msg/Path.h>

#include <cstdint>
#include <string>

#include "asymov/ros2/messages.h"

namespace asymov::ros2::internal {

// Seconds (plan time, >= 0) as a ROS time; negative values clamp to 0.
builtin_interfaces::msg::Time toRosTime(double seconds);
double fromRosTime(const builtin_interfaces::msg::Time& time);
// A planar pose as a 3D pose: z given, rotation `yaw` about z.
geometry_msgs::msg::Pose toRosPose(double x, double y, double z, double yaw);
double yawOf(const geometry_msgs::msg::Quaternion& q);

// How a plan is stamped: its frame, and the ROS time of plan time 0 (nanoseconds since the epoch;
// the bridge takes the wall clock when it publishes).
struct Stamping {
  std::string frame_id = "map";
  std::int64_t origin_ns = 0;
};
builtin_interfaces::msg::Time rosTimeOfNanoseconds(std::int64_t ns);
std::int64_t nanosecondsOf(const builtin_interfaces::msg::Time& time);
std::int64_t wallClockNanoseconds();

// The path's header: frame and origin; each pose: frame and origin + its plan time.
nav_msgs::msg::Path toDds(const RobotPath& path, const Stamping& stamping = {});
// Pose times relative to the header's stamp (the plan's start).
RobotPath fromDds(const std::string& robot, const nav_msgs::msg::Path& path);
asymov_msgs::msg::PlanResult toDds(const PlanResultMsg& result, const Stamping& stamping = {});
PlanResultMsg fromDds(const asymov_msgs::msg::PlanResult& result);
asymov_msgs::msg::PlanProgress toDds(const PlanProgressMsg& progress);
PlanProgressMsg fromDds(const asymov_msgs::msg::PlanProgress& progress);
asymov_msgs::msg::PlanRequest toDds(const PlanRequestMsg& request);
PlanRequestMsg fromDds(const asymov_msgs::msg::PlanRequest& request);
// The Plan action's goal as a request under `correlation_id`; a result as the action's result.
PlanRequestMsg fromDds(const asymov_msgs::action::Plan_Goal& goal, const std::string& correlation_id);
asymov_msgs::action::Plan_Result toActionResult(const PlanResultMsg& result, const Stamping& stamping);

}  // namespace asymov::ros2::internal
