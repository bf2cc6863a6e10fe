// ROS 2 topic names of the bridge.
#include "asymov/ros2/topics.h"

#include <algorithm>
#include <cctype>

namespace asymov::ros2 {

std::string rosToken(std::string_view name) {
  std::string token;
  for (char c : name) {
    const auto u = static_cast<unsigned char>(c);
    token += (std::isalnum(u) != 0 || c == '_') ? c : '_';
  }
  if (token.empty() || std::isdigit(static_cast<unsigned char>(token.front())) != 0) token.insert(0, "_");
  return token;
}

std::string robotPathTopic(std::string_view robot) { return Ros2Topics().robotPath(robot); }

Ros2Topics::Ros2Topics(std::string_view ros_namespace)
    : prefix("rt/" + std::string(ros_namespace) + "/"),
      scene_markers(prefix + "scene_markers"),
      plan_markers(prefix + "plan_markers"),
      plan_request(prefix + "plan_request"),
      plan_result(prefix + "plan_result"),
      plan_progress(prefix + "plan_progress") {}

std::string Ros2Topics::robotPath(std::string_view robot) const { return prefix + rosToken(robot) + "/path"; }

StatusOr<Ros2Options> checkRos2Options(Ros2Options options) {
  std::string& ns = options.ros_namespace;
  if (!ns.empty() && ns.front() == '/') ns.erase(0, 1);
  const std::string bad = "--ros-namespace '" + options.ros_namespace + "': ";
  if (ns.empty()) return invalidArgument(bad + "empty (the bridge's topics need a namespace, e.g. asymov)");
  std::size_t start = 0;
  while (start <= ns.size()) {
    const std::size_t slash = std::min(ns.find('/', start), ns.size());
    const std::string_view token = std::string_view(ns).substr(start, slash - start);
    if (token.empty()) return invalidArgument(bad + "empty name between '/' (or a trailing '/')");
    if (std::isdigit(static_cast<unsigned char>(token.front())) != 0)
      return invalidArgument(bad + "'" + std::string(token) + "' starts with a digit");
    for (char c : token) {
      if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_')
        return invalidArgument(bad + "'" + std::string(1, c) +
                               "' is not allowed (letters, digits, '_', '/')");
    }
    start = slash + 1;
  }
  const std::string& node = options.node_name;
  if (node.empty() || std::isdigit(static_cast<unsigned char>(node.front())) != 0 ||
      !std::all_of(node.begin(), node.end(),
                   [](char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; })) {
    return invalidArgument("ROS 2 node name '" + node +
                           "': letters, digits and '_', not starting with a digit");
  }
  if (options.frame_id.empty()) return invalidArgument("--frame-id: empty");
  for (char c : options.frame_id) {
    if (std::isspace(static_cast<unsigned char>(c)) != 0 || std::iscntrl(static_cast<unsigned char>(c)) != 0)
      return invalidArgument("--frame-id '" + options.frame_id + "': no spaces or control characters");
  }
  return options;
}

std::string rosTopicName(std::string_view dds_topic) {
  if (dds_topic.substr(0, 3) == "rt/") return "/" + std::string(dds_topic.substr(3));
  return std::string(dds_topic);
}

}  // namespace asymov::ros2
