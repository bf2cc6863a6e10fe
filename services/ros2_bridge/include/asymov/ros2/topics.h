// ROS 2 topic names of the asymov bridge (DDS names: ROS 2 topic /asymov/x is DDS topic rt/asymov/x)
// and the frame every published pose is expressed in. See docs/ros2.md.
#pragma once

#include <string>
#include <string_view>

#include "asymov/core/status.h"

namespace asymov::ros2 {

// Default fixed frame of every pose and marker (set RViz 2's "Fixed Frame" to it).
inline constexpr const char* kFrameId = "map";
// Default ROS 2 namespace of the bridge's topics.
inline constexpr const char* kNamespace = "asymov";

// Where the bridge's topics live and which frame its poses are in (--ros-namespace, --frame-id).
struct Ros2Options {
  std::string ros_namespace = kNamespace;  // "asymov", "robots/asymov" (no leading or trailing '/')
  std::string frame_id = kFrameId;
  // The ROS 2 node the bridge announces on ros_discovery_info (ros2 node list: /<namespace>/<name>).
  std::string node_name = "asymov_bridge";
};
// A namespace is tokens of [A-Za-z0-9_] (not starting with a digit) separated by single '/', as ROS 2
// names are; a leading '/' is accepted and dropped. The frame id: non-empty, no whitespace. The node
// name: one such token.
StatusOr<Ros2Options> checkRos2Options(Ros2Options options);

// The DDS names of the bridge's topics under a namespace (the k*Topic constants: under "asymov").
struct Ros2Topics {
  explicit Ros2Topics(std::string_view ros_namespace = kNamespace);
  std::string prefix;  // "rt/<namespace>/"
  std::string scene_markers, plan_markers, plan_request, plan_result, plan_progress;
  std::string robotPath(std::string_view robot) const;
};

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
// The robot's name as a ROS 2 name token (the rule above).
std::string rosToken(std::string_view name);

// The DDS topic of the ROS 2 graph (rmw_dds_common/msg/ParticipantEntitiesInfo, RELIABLE,
// TRANSIENT_LOCAL, KEEP_LAST 1): what ros2 node list and rqt_graph read.
inline constexpr const char* kDiscoveryInfoTopic = "ros_discovery_info";

// ROS 2's names for DDS: "rt/asymov/x" -> "/asymov/x" (unchanged when there is no "rt/" prefix).
std::string rosTopicName(std::string_view dds_topic);

}  // namespace asymov::ros2
