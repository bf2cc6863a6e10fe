// ROS 2 topic names of the asymov bridge (DDS names: ROS 2 topic /asymov/x is DDS topic rt/asymov/x)
// and the frame every published pose is expressed in. See docs/ros2.md.
#pragma once

#include <string>
#include <string_view>

namespace asymov::ros2 {

// Fixed frame of every pose and marker (set RViz 2's "Fixed Frame" to it).
inline constexpr const char* kFrameId = "map";

// visualization_msgs/MarkerArray, TRANSIENT_LOCAL: obstacles, objects, regions, robots of the scene.
inline constexpr const char* kSceneMarkersTopic = "rt/asymov/scene_markers";
// visualization_msgs/MarkerArray, TRANSIENT_LOCAL: one LINE_STRIP per robot path, object placements.
inline constexpr const char* kPlanMarkersTopic = "rt/asymov/plan_markers";
// asymov_msgs/PlanRequest, VOLATILE: requests from ROS 2 nodes (the bridge subscribes).
inline constexpr const char* kPlanRequestTopic = "rt/asymov/plan_request";
// asymov_msgs/PlanResult, VOLATILE: one per request, same correlation_id.
inline constexpr const char* kPlanResultTopic = "rt/asymov/plan_result";
// asymov_msgs/PlanProgress, VOLATILE: progress of running requests.
inline constexpr const char* kPlanProgressTopic = "rt/asymov/plan_progress";

// nav_msgs/Path of one robot, TRANSIENT_LOCAL: "rt/asymov/<robot>/path". Characters a ROS 2 topic
// name cannot hold (anything but [A-Za-z0-9_]) become '_'; a leading digit gets a '_' prefix.
std::string robotPathTopic(std::string_view robot);

// ROS 2's names for DDS: "rt/asymov/x" -> "/asymov/x" (unchanged when there is no "rt/" prefix).
std::string rosTopicName(std::string_view dds_topic);

}  // namespace asymov::ros2
