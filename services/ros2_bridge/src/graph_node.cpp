// GraphNode: the process's node on ros_discovery_info.
#include "asymov/ros2/graph_node.h"

#include <rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h>

#include <CLI/CLI.hpp>
#include <array>
#include <cstring>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <mutex>

#include "asymov/ros2/topics.h"
#include "internal/ros2_qos.h"

namespace asymov::ros2 {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace internal {
struct GraphEndpoints {
  fdds::DataWriter* writer = nullptr;
  std::mutex mutex;  // serialises announcements
};
}  // namespace internal

namespace {

rmw_dds_common::msg::Gid gidOf(const rtps::GUID_t& guid) {
  rmw_dds_common::msg::Gid gid;
  std::array<std::uint8_t, 16> data{};
  std::memcpy(data.data(), guid.guidPrefix.value, 12);
  std::memcpy(data.data() + 12, guid.entityId.value, 4);
  gid.data(data);
  return gid;
}

}  // namespace

GraphNode::GraphNode(std::shared_ptr<transport::Participant> participant, std::string ros_namespace,
                     std::string node_name)
    : participant_(std::move(participant)),
      ros_namespace_(std::move(ros_namespace)),
      node_name_(std::move(node_name)),
      endpoints_(std::make_unique<internal::GraphEndpoints>()) {}

StatusOr<std::unique_ptr<GraphNode>> GraphNode::create(std::shared_ptr<transport::Participant> participant,
                                                       std::string ros_namespace, std::string node_name) {
  if (participant == nullptr || participant->get() == nullptr)
    return invalidArgument("ros2: GraphNode::create needs a participant");
  Ros2Options options;
  options.ros_namespace = std::move(ros_namespace);
  options.node_name = std::move(node_name);
  auto checked = checkRos2Options(options);
  if (!checked.isOk()) return checked.status();
  std::unique_ptr<GraphNode> self(new GraphNode(participant, checked->ros_namespace, checked->node_name));
  auto topic =
      participant->topic<rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType>(kDiscoveryInfoTopic);
  if (!topic.isOk()) return topic.status();
  self->endpoints_->writer = participant->publisher()->create_datawriter(
      *topic, internal::rosWriterQos(internal::Latching::kTransientLocal));
  if (self->endpoints_->writer == nullptr)
    return participant->endpointRefused(true, kDiscoveryInfoTopic, "ros2: ");
  return self;
}

GraphNode::~GraphNode() {
  if (endpoints_->writer != nullptr) participant_->publisher()->delete_datawriter(endpoints_->writer);
}

Status GraphNode::announce(const std::vector<rtps::GUID_t>& readers,
                           const std::vector<rtps::GUID_t>& writers) {
  rmw_dds_common::msg::ParticipantEntitiesInfo info;
  info.gid(gidOf(participant_->get()->guid()));
  rmw_dds_common::msg::NodeEntitiesInfo node;
  node.node_namespace("/" + ros_namespace_);
  node.node_name(node_name_);
  for (const auto& guid : readers) node.reader_gid_seq().push_back(gidOf(guid));
  for (const auto& guid : writers) node.writer_gid_seq().push_back(gidOf(guid));
  info.node_entities_info_seq().push_back(std::move(node));
  std::lock_guard lock(endpoints_->mutex);
  if (!endpoints_->writer->write(&info))
    return unavailable("ros2: DDS write on topic '" + std::string(kDiscoveryInfoTopic) + "' failed");
  return Status::ok();
}

void addGraphNodeFlags(CLI::App& app, GraphNodeFlags& flags) {
  app.add_flag("--ros2", flags.enabled,
               "be a node of the ROS 2 graph (ros2 node list: /<namespace>/<id>, on ros_discovery_info)");
  app.add_option("--ros-namespace", flags.ros_namespace,
                 "--ros2: ROS 2 namespace of the node (default asymov)");
}

StatusOr<std::shared_ptr<GraphNode>> startGraphNode(
    const std::shared_ptr<transport::Participant>& participant, const GraphNodeFlags& flags,
    const std::string& id) {
  if (!flags.enabled) return std::shared_ptr<GraphNode>();
  auto node = GraphNode::create(participant, flags.ros_namespace, rosToken(id));
  if (!node.isOk()) return Status(node.status().code(), "--ros2: " + node.status().message());
  if (Status st = (*node)->announce({}, {}); !st.isOk()) return st;
  return std::shared_ptr<GraphNode>(std::move(*node));
}

}  // namespace asymov::ros2
