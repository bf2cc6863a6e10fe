// GraphNode: this process's participant as a ROS 2 node /<namespace>/<name> of the ROS 2 graph
// (`ros2 node list`, rqt_graph): a ParticipantEntitiesInfo sample on ros_discovery_info (RELIABLE,
// TRANSIENT_LOCAL, KEEP_LAST 1) listing the node and the GIDs of its ROS 2 readers and writers, as
// rmw_fastrtps publishes it. Used by the ROS 2 bridge (the coordinator's node) and by workers started
// with --ros2 (nodes without ROS 2 topics). A small library: workers link it without the bridge.
#pragma once

#include <fastdds/rtps/common/Guid.h>

#include <memory>
#include <string>
#include <vector>

#include "asymov/core/status.h"
#include "asymov/transport/participant.h"

namespace CLI {
class App;
}

namespace asymov::ros2 {

namespace internal {
struct GraphEndpoints;
}

class GraphNode {
 public:
  // `ros_namespace` and `node_name` as checkRos2Options accepts them (topics.h).
  static StatusOr<std::unique_ptr<GraphNode>> create(std::shared_ptr<transport::Participant> participant,
                                                     std::string ros_namespace, std::string node_name);
  ~GraphNode();
  GraphNode(const GraphNode&) = delete;
  GraphNode& operator=(const GraphNode&) = delete;

  // Announces the node with these endpoints (all of them: each call replaces the last).
  Status announce(const std::vector<eprosima::fastrtps::rtps::GUID_t>& readers,
                  const std::vector<eprosima::fastrtps::rtps::GUID_t>& writers);
  const std::string& nodeName() const { return node_name_; }

 private:
  GraphNode(std::shared_ptr<transport::Participant> participant, std::string ros_namespace,
            std::string node_name);
  std::shared_ptr<transport::Participant> participant_;
  std::string ros_namespace_, node_name_;
  std::unique_ptr<internal::GraphEndpoints> endpoints_;
};

// --ros2 / --ros-namespace for a process that is a ROS 2 node only (the workers).
struct GraphNodeFlags {
  bool enabled = false;
  std::string ros_namespace = "asymov";
};
void addGraphNodeFlags(CLI::App& app, GraphNodeFlags& flags);
// The node of a worker `id` ("roadmap-1234" -> /<ns>/roadmap_1234), or nullptr without --ros2.
StatusOr<std::shared_ptr<GraphNode>> startGraphNode(
    const std::shared_ptr<transport::Participant>& participant, const GraphNodeFlags& flags,
    const std::string& id);

}  // namespace asymov::ros2
