// ROS 2 topic names of the bridge.
#include "asymov/ros2/topics.h"

#include <cctype>

namespace asymov::ros2 {

std::string robotPathTopic(std::string_view robot) {
  std::string token;
  for (char c : robot) {
    const auto u = static_cast<unsigned char>(c);
    token += (std::isalnum(u) != 0 || c == '_') ? c : '_';
  }
  if (token.empty() || std::isdigit(static_cast<unsigned char>(token.front())) != 0) token.insert(0, "_");
  return "rt/asymov/" + token + "/path";
}

std::string rosTopicName(std::string_view dds_topic) {
  if (dds_topic.substr(0, 3) == "rt/") return "/" + std::string(dds_topic.substr(3));
  return std::string(dds_topic);
}

}  // namespace asymov::ros2
