// Ros2Bridge: Fast DDS writers and a reader with ROS 2 names and QoS, and the conversions in between.
#include "asymov/ros2/ros2_bridge.h"

#include <asymov_msgs/msg/PlanProgressPubSubTypes.h>
#include <asymov_msgs/msg/PlanRequestPubSubTypes.h>
#include <asymov_msgs/msg/PlanResultPubSubTypes.h>
#include <fastdds/rtps/common/InstanceHandle.h>
#include <nav_msgs/msg/PathPubSubTypes.h>
#include <spdlog/spdlog.h>
#include <visualization_msgs/msg/MarkerArrayPubSubTypes.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <exception>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <map>
#include <mutex>
#include <string>
#include <thread>

#include "asymov/ros2/graph_node.h"
#include "internal/dds_conversions.h"
#include "internal/hex.h"
#include "internal/markers.h"
#include "internal/ros2_qos.h"

namespace asymov::ros2 {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

namespace internal {

// The GUID prefix of a participant, 24 hex digits.
std::string prefixHex(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  return hexOf(prefix.value, sizeof prefix.value);
}

// Takes PlanRequest samples on the listener thread and hands them to the current handler.
class RequestListener : public fdds::DataReaderListener {
 public:
  void setHandler(Ros2Bridge::PlanRequestHandler handler) {
    std::lock_guard lock(mutex_);
    handler_ = std::move(handler);
  }
  void on_data_available(fdds::DataReader* reader) override {
    asymov_msgs::msg::PlanRequest sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      Ros2Bridge::PlanRequestHandler handler;
      {
        std::lock_guard lock(mutex_);
        handler = handler_;
      }
      if (!handler) {
        spdlog::warn("ros2: plan request '{}' dropped: no handler", sample.correlation_id());
        continue;
      }
      try {
        PlanRequestMsg request = fromDds(sample);
        request.requester = prefixHex(info.sample_identity.writer_guid().guidPrefix);
        handler(request);
      } catch (const std::exception& e) {
        spdlog::error("ros2: plan request handler threw: {}", e.what());
      } catch (...) {
        spdlog::error("ros2: plan request handler threw an unknown exception");
      }
      sample = asymov_msgs::msg::PlanRequest();
    }
  }

 private:
  std::mutex mutex_;
  Ros2Bridge::PlanRequestHandler handler_;
};

// Counts the matched readers of the result topic per participant (Fast DDS 2.9 does not implement
// DataWriter::get_matched_subscriptions), with when the first of them matched.
class ResultMatchListener : public fdds::DataWriterListener {
 public:
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& status) override {
    const auto guid = eprosima::fastrtps::rtps::iHandle2GUID(status.last_subscription_handle);
    std::lock_guard lock(mutex_);
    if (status.current_count_change > 0) {
      auto [it, fresh] = readers_.try_emplace(prefixHex(guid.guidPrefix), Matched{0, Clock::now()});
      ++it->second.count;
    }
    if (status.current_count_change < 0) {
      auto it = readers_.find(prefixHex(guid.guidPrefix));
      if (it != readers_.end() && --it->second.count <= 0) readers_.erase(it);
    }
  }
  // A reader of `participant` matched at least `age` ago.
  bool has(const std::string& participant, Clock::duration age) const {
    std::lock_guard lock(mutex_);
    auto it = readers_.find(participant);
    return it != readers_.end() && Clock::now() - it->second.since >= age;
  }

 private:
  struct Matched {
    int count;
    Clock::time_point since;
  };
  mutable std::mutex mutex_;
  std::map<std::string, Matched> readers_;
};

struct BridgeEndpoints {
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  fdds::DataWriter* scene_markers = nullptr;
  fdds::DataWriter* plan_markers = nullptr;
  fdds::DataWriter* progress = nullptr;
  fdds::DataWriter* result = nullptr;
  fdds::DataReader* request = nullptr;
  std::unique_ptr<GraphNode> graph;  // ros_discovery_info
  RequestListener request_listener;
  ResultMatchListener result_listener;
  mutable std::mutex mutex;                               // guards path_writers and serialises writes
  std::map<std::string, fdds::DataWriter*> path_writers;  // by DDS topic name
  // Endpoints of the same node made elsewhere (addNodeEndpoints): services, actions.
  std::vector<eprosima::fastrtps::rtps::GUID_t> extra_readers, extra_writers;

  std::vector<fdds::DataWriter*> writers() const {
    std::vector<fdds::DataWriter*> all{scene_markers, plan_markers, progress, result};
    for (const auto& [topic, writer] : path_writers) all.push_back(writer);
    return all;
  }
};

}  // namespace internal

namespace {

template <typename PubSubT>
StatusOr<fdds::DataWriter*> makeWriter(transport::Participant& participant, const std::string& topic_name,
                                       internal::Latching latching,
                                       fdds::DataWriterListener* listener = nullptr) {
  auto topic = participant.topic<PubSubT>(topic_name);
  if (!topic.isOk()) return topic.status();
  fdds::DataWriter* writer = participant.publisher()->create_datawriter(
      *topic, internal::rosWriterQos(latching), listener,
      listener != nullptr ? fdds::StatusMask::publication_matched() : fdds::StatusMask::none());
  if (writer == nullptr) return participant.endpointRefused(true, topic_name, "ros2: ");
  return writer;
}

// How long a write waits for the readers to acknowledge the writer's earlier samples.
constexpr std::int32_t kSyncWaitMs = 500;

Status write(fdds::DataWriter* writer, void* sample) {
  // A Cyclone DDS reader that has not yet had a heartbeat of this writer drops a sample that comes in
  // fragments and never asks for it again (docs/ros2.md). A reader that acknowledged the earlier
  // samples has had one: wait for that first (bounded: a reader that went away is not waited for
  // long). On B5, planned in 70 ms, the 260 kB plan result followed the small result of a broken
  // request within the 100 ms heartbeat period and was lost (one run in five).
  (void)writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, kSyncWaitMs * 1'000'000U));
  if (!writer->write(sample)) {
    return unavailable("ros2: DDS write on topic '" + writer->get_topic()->get_name() + "' failed");
  }
  return Status::ok();
}

}  // namespace

Status Ros2Bridge::publishGraph() {
  auto& e = *endpoints_;
  std::vector<eprosima::fastrtps::rtps::GUID_t> readers{e.request->guid()}, writers;
  readers.insert(readers.end(), e.extra_readers.begin(), e.extra_readers.end());
  for (fdds::DataWriter* writer : e.writers()) writers.push_back(writer->guid());
  writers.insert(writers.end(), e.extra_writers.begin(), e.extra_writers.end());
  return e.graph->announce(readers, writers);
}

Status Ros2Bridge::addNodeEndpoints(const std::vector<eprosima::fastrtps::rtps::GUID_t>& readers,
                                    const std::vector<eprosima::fastrtps::rtps::GUID_t>& writers) {
  auto& e = *endpoints_;
  std::lock_guard lock(e.mutex);
  e.extra_readers.insert(e.extra_readers.end(), readers.begin(), readers.end());
  e.extra_writers.insert(e.extra_writers.end(), writers.begin(), writers.end());
  return publishGraph();
}

Ros2Bridge::Ros2Bridge(std::shared_ptr<transport::Participant> participant, Ros2Options options)
    : participant_(std::move(participant)),
      options_(std::move(options)),
      topics_(options_.ros_namespace),
      endpoints_(std::make_unique<internal::BridgeEndpoints>()) {}

StatusOr<std::unique_ptr<Ros2Bridge>> Ros2Bridge::create(const transport::TransportOptions& options,
                                                         const std::string& name, const Ros2Options& ros2) {
  auto participant = transport::ParticipantFactory::create(options, name);
  if (!participant.isOk()) return participant.status();
  return create(*participant, ros2);
}

StatusOr<std::unique_ptr<Ros2Bridge>> Ros2Bridge::create(std::shared_ptr<transport::Participant> participant,
                                                         const Ros2Options& ros2) {
  if (participant == nullptr || participant->get() == nullptr) {
    return invalidArgument("ros2: Ros2Bridge::create needs a participant");
  }
  auto checked = checkRos2Options(ros2);
  if (!checked.isOk()) return checked.status();
  std::unique_ptr<Ros2Bridge> bridge(new Ros2Bridge(participant, *checked));
  const Ros2Topics& topics = bridge->topics_;
  auto& e = *bridge->endpoints_;
  e.publisher = participant->publisher();
  e.subscriber = participant->subscriber();
  using internal::Latching;
  auto scene = makeWriter<visualization_msgs::msg::MarkerArrayPubSubType>(*participant, topics.scene_markers,
                                                                          Latching::kTransientLocal);
  if (!scene.isOk()) return scene.status();
  e.scene_markers = *scene;
  auto plan = makeWriter<visualization_msgs::msg::MarkerArrayPubSubType>(*participant, topics.plan_markers,
                                                                         Latching::kTransientLocal);
  if (!plan.isOk()) return plan.status();
  e.plan_markers = *plan;
  auto progress = makeWriter<asymov_msgs::msg::PlanProgressPubSubType>(*participant, topics.plan_progress,
                                                                       Latching::kVolatile);
  if (!progress.isOk()) return progress.status();
  e.progress = *progress;
  auto result = makeWriter<asymov_msgs::msg::PlanResultPubSubType>(*participant, topics.plan_result,
                                                                   Latching::kVolatile, &e.result_listener);
  if (!result.isOk()) return result.status();
  e.result = *result;

  auto request_topic = participant->topic<asymov_msgs::msg::PlanRequestPubSubType>(topics.plan_request);
  if (!request_topic.isOk()) return request_topic.status();
  e.request = e.subscriber->create_datareader(*request_topic, internal::rosReaderQos(Latching::kVolatile),
                                              &e.request_listener, fdds::StatusMask::data_available());
  if (e.request == nullptr) {
    return participant->endpointRefused(false, topics.plan_request, "ros2: ");
  }
  // The node graph: this participant is the ROS 2 node /<namespace>/<node_name>.
  auto graph = GraphNode::create(participant, bridge->options_.ros_namespace, bridge->options_.node_name);
  if (!graph.isOk()) return graph.status();
  e.graph = std::move(*graph);
  {
    std::lock_guard lock(e.mutex);
    if (Status st = bridge->publishGraph(); !st.isOk()) return st;
  }
  return bridge;
}

Ros2Bridge::~Ros2Bridge() {
  auto& e = *endpoints_;
  if (e.request != nullptr) {
    e.request->set_listener(nullptr);
    e.subscriber->delete_datareader(e.request);
  }
  std::lock_guard lock(e.mutex);
  for (fdds::DataWriter* writer : e.writers()) {
    if (writer != nullptr) e.publisher->delete_datawriter(writer);
  }
}

Status Ros2Bridge::publishScene(const geometry::Scene& scene) {
  const internal::Stamping stamping{options_.frame_id, internal::wallClockNanoseconds()};
  auto markers = internal::sceneMarkers(scene, stamping);
  std::lock_guard lock(endpoints_->mutex);
  // A new scene clears the last plan: each robot's path becomes its initial pose, the plan markers a
  // lone DELETEALL. These small first samples also bring ROS 2 readers in sync with the writers
  // before a large (fragmented) plan follows.
  for (const geometry::RobotModel& robot : scene.robots) {
    auto writer = pathWriter(robot.name);
    if (!writer.isOk()) return writer.status();
    auto path = internal::toDds(
        RobotPath{robot.name, {{0.0, robot.initial.x, robot.initial.y, robot.initial.yaw}}}, stamping);
    if (Status s = write(*writer, &path); !s.isOk()) return s;
  }
  auto cleared = internal::planMarkers(plan::PlanFile{}, {}, stamping);
  if (Status s = write(endpoints_->plan_markers, &cleared); !s.isOk()) return s;
  return write(endpoints_->scene_markers, &markers);
}

Status Ros2Bridge::publishPlan(const plan::PlanFile& plan) {
  std::vector<RobotPath> paths = robotPaths(plan);
  const internal::Stamping stamping{options_.frame_id, internal::wallClockNanoseconds()};
  auto markers = internal::planMarkers(plan, paths, stamping);
  auto& e = *endpoints_;
  std::lock_guard lock(e.mutex);
  for (const RobotPath& path : paths) {
    auto writer = pathWriter(path.robot);
    if (!writer.isOk()) return writer.status();
    auto sample = internal::toDds(path, stamping);
    if (Status s = write(*writer, &sample); !s.isOk()) return s;
  }
  return write(e.plan_markers, &markers);
}

StatusOr<fdds::DataWriter*> Ros2Bridge::pathWriter(const std::string& robot) {
  auto& e = *endpoints_;
  std::string topic = topics_.robotPath(robot);
  if (auto it = e.path_writers.find(topic); it != e.path_writers.end()) return it->second;
  auto writer =
      makeWriter<nav_msgs::msg::PathPubSubType>(*participant_, topic, internal::Latching::kTransientLocal);
  if (!writer.isOk()) return writer.status();
  e.path_writers.emplace(topic, *writer);
  if (Status st = publishGraph(); !st.isOk())
    spdlog::warn("ros2: {}", st.toString());  // a new writer of the node
  return *writer;
}

Status Ros2Bridge::publishProgress(const PlanProgressMsg& progress) {
  auto sample = internal::toDds(progress);
  std::lock_guard lock(endpoints_->mutex);
  return write(endpoints_->progress, &sample);
}

Status Ros2Bridge::publishAccepted(const std::string& correlation_id) {
  PlanResultMsg accepted;
  accepted.correlation_id = correlation_id;
  accepted.exit_code = kAcceptedExitCode;
  accepted.status = kAcceptedStatus;
  accepted.diagnostics = "planning; the result follows with the same correlation_id";
  if (Status st = publishResult(accepted); !st.isOk()) return st;
  // Twice, the second once the first is acknowledged: a Cyclone DDS reader that matched this writer
  // after the writer's first heartbeat has no reliable session yet, drops the first sample, and
  // starts its session after it at the next heartbeat (100 ms). Seen in the interop test: 4 of 20
  // fresh nodes in a row lost the one ACCEPTED, under load.
  (void)endpoints_->result->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 500'000'000));
  return publishResult(accepted);
}

Status Ros2Bridge::publishResult(const PlanResultMsg& result) {
  auto sample =
      internal::toDds(result, internal::Stamping{options_.frame_id, internal::wallClockNanoseconds()});
  std::lock_guard lock(endpoints_->mutex);
  return write(endpoints_->result, &sample);
}

void Ros2Bridge::onPlanRequest(PlanRequestHandler handler) {
  endpoints_->request_listener.setHandler(std::move(handler));
}

bool Ros2Bridge::waitForAcknowledgments(const Deadline& deadline) {
  std::vector<fdds::DataWriter*> writers;
  {
    std::lock_guard lock(endpoints_->mutex);
    writers = endpoints_->writers();
  }
  // Progress is transient: a reader that lags behind on it must not hold up the process exit.
  std::erase(writers, endpoints_->progress);
  for (fdds::DataWriter* writer : writers) {
    double left = std::clamp(deadline.secondsLeft(), 0.0, 1e6);
    auto sec = static_cast<std::int32_t>(left);
    auto nanosec = static_cast<std::uint32_t>((left - sec) * 1e9);
    if (writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(sec, nanosec)) !=
        ReturnCode::RETCODE_OK) {
      spdlog::warn("ros2: not every reader of '{}' acknowledged in time", writer->get_topic()->get_name());
      return false;
    }
  }
  return true;
}

bool Ros2Bridge::waitForResultSubscribers(int count, const Deadline& deadline) const {
  while (resultSubscribers() < count) {
    if (deadline.expired()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

bool Ros2Bridge::waitForRequester(const PlanRequestMsg& request, const Deadline& deadline) const {
  if (request.requester.empty()) return waitForResultSubscribers(1, deadline);
  // Matched, and long enough ago for the reliable session to have started: a reader's session
  // starts with the writer's first heartbeat (Fast DDS sends it 12 ms after the match), and a
  // Cyclone DDS reader drops what arrives before it (ros2/rmw_cyclonedds#367; in the interop test,
  // 1 of 20 fresh nodes lost the ACCEPTED answer written right after the match).
  constexpr auto kSessionStart = std::chrono::milliseconds(250);
  while (!endpoints_->result_listener.has(request.requester, kSessionStart)) {
    if (deadline.expired()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

int Ros2Bridge::resultSubscribers() const {
  fdds::PublicationMatchedStatus status;
  endpoints_->result->get_publication_matched_status(status);
  return status.current_count;
}

int Ros2Bridge::requestPublishers() const {
  fdds::SubscriptionMatchedStatus status;
  endpoints_->request->get_subscription_matched_status(status);
  return status.current_count;
}

std::vector<std::string> Ros2Bridge::pathTopics() const {
  std::lock_guard lock(endpoints_->mutex);
  std::vector<std::string> topics;
  for (const auto& [topic, writer] : endpoints_->path_writers) topics.push_back(topic);
  return topics;
}

}  // namespace asymov::ros2
