// Conversions between the bridge's plain structs (messages.h) and the generated ROS 2 DDS types.
#pragma once

#include <asymov_msgs/msg/PlanProgress.h>
#include <asymov_msgs/msg/PlanRequest.h>
#include <asymov_msgs/msg/PlanResult.h>
#include <builtin_interfaces/msg/Time.h>
#include <geometry_msgs/msg/Pose.h>
#include <nav_msgs/msg/Path.h>

#include "asymov/ros2/messages.h"

namespace asymov::ros2::internal {

// Seconds (plan time, >= 0) as a ROS time; negative values clamp to 0.
builtin_interfaces::msg::Time toRosTime(double seconds);
double fromRosTime(const builtin_interfaces::msg::Time& time);
// A planar pose as a 3D pose: z given, rotation `yaw` about z.
geometry_msgs::msg::Pose toRosPose(double x, double y, double z, double yaw);
double yawOf(const geometry_msgs::msg::Quaternion& q);

nav_msgs::msg::Path toDds(const RobotPath& path);
RobotPath fromDds(const std::string& robot, const nav_msgs::msg::Path& path);
asymov_msgs::msg::PlanResult toDds(const PlanResultMsg& result);
PlanResultMsg fromDds(const asymov_msgs::msg::PlanResult& result);
asymov_msgs::msg::PlanProgress toDds(const PlanProgressMsg& progress);
PlanProgressMsg fromDds(const asymov_msgs::msg::PlanProgress& progress);
asymov_msgs::msg::PlanRequest toDds(const PlanRequestMsg& request);
PlanRequestMsg fromDds(const asymov_msgs::msg::PlanRequest& request);

}  // namespace asymov::ros2::internal
