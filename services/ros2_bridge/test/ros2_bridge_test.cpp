// Ros2Bridge over Fast DDS, seen from a second participant like a ROS 2 node would: ROS topic and
// type names on the wire (from discovery), ROS QoS (late joiners get the latched topics, the result
// topic is volatile), and every message's contents.
#include "asymov/ros2/ros2_bridge.h"

#include <asymov_msgs/msg/PlanRequestPubSubTypes.h>
#include <asymov_msgs/msg/PlanResultPubSubTypes.h>
#include <asymov_msgs/srv/ValidatePlan_RequestPubSubTypes.h>
#include <asymov_msgs/srv/ValidatePlan_ResponsePubSubTypes.h>
#include <fastdds/rtps/common/WriteParams.h>
#include <gtest/gtest.h>
#include <nav_msgs/msg/PathPubSubTypes.h>
#include <rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h>
#include <visualization_msgs/msg/MarkerArrayPubSubTypes.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "asymov/plan/plan_json.h"
#include "asymov/ros2/validate_plan_service.h"
#include "internal/dds_conversions.h"
#include "internal/ros2_qos.h"
#include "plan_fixture.h"
#include "private_domain.h"

namespace asymov::ros2 {
namespace {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
using namespace std::chrono_literals;

constexpr auto kWait = 20s;  // bound of every wait (discovery on loopback takes milliseconds)

std::uint32_t privateDomain() { return testing::privateDomainId(); }

// The "ROS 2 node": a bare participant that records what remote writers it discovers.
class Peer : public fdds::DomainParticipantListener {
 public:
  explicit Peer(std::uint32_t domain) {
    participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(
        domain, fdds::PARTICIPANT_QOS_DEFAULT, this, fdds::StatusMask::none());
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  }
  ~Peer() override {
    participant_->set_listener(nullptr);
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  void on_publisher_discovery(fdds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != eprosima::fastrtps::rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    std::lock_guard lock(mutex_);
    writer_types_[info.info.topicName().to_string()] = info.info.typeName().to_string();
    changed_.notify_all();
  }
  // The type name announced by the remote writer of `topic` ("" if none within kWait).
  std::string remoteWriterType(const std::string& topic) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, kWait, [&] { return writer_types_.count(topic) != 0; });
    auto it = writer_types_.find(topic);
    return it == writer_types_.end() ? "" : it->second;
  }
  template <typename PubSubT>
  fdds::Topic* topic(const std::string& name) {
    fdds::TypeSupport type(new PubSubT());
    type.register_type(participant_);
    if (auto* existing = participant_->find_topic(name, eprosima::fastrtps::Duration_t(0, 0)))
      return existing;
    return participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  }
  fdds::Publisher* publisher() const { return publisher_; }
  fdds::Subscriber* subscriber() const { return subscriber_; }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::string, std::string> writer_types_;
};

// A reader collecting every sample of one topic.
template <typename PubSubT>
class Collector : public fdds::DataReaderListener {
 public:
  using Data = typename PubSubT::type;
  Collector(Peer& peer, const std::string& topic, internal::Latching latching) : peer_(peer) {
    reader_ =
        peer.subscriber()->create_datareader(peer.topic<PubSubT>(topic), internal::rosReaderQos(latching),
                                             this, fdds::StatusMask::data_available());
  }
  ~Collector() override {
    reader_->set_listener(nullptr);
    peer_.subscriber()->delete_datareader(reader_);
  }
  void on_data_available(fdds::DataReader* reader) override {
    Data sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard lock(mutex_);
      samples_.push_back(sample);
      changed_.notify_all();
    }
  }
  // Samples once there are at least `count` (fewer after kWait).
  std::vector<Data> waitFor(std::size_t count) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, kWait, [&] { return samples_.size() >= count; });
    return samples_;
  }
  bool waitMatched() {
    for (auto until = std::chrono::steady_clock::now() + kWait; std::chrono::steady_clock::now() < until;) {
      fdds::SubscriptionMatchedStatus status;
      reader_->get_subscription_matched_status(status);
      if (status.current_count > 0) return true;
      std::this_thread::sleep_for(5ms);
    }
    return false;
  }
  fdds::DataReader* reader() const { return reader_; }

 private:
  Peer& peer_;
  fdds::DataReader* reader_ = nullptr;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Data> samples_;
};

plan::PlanFile smallPlan() {
  plan::PlanFile plan;
  plan.bodies.push_back({"f1", "robot", {}, {0, 0, 0}, {4, 0, 0}});
  plan.bodies.push_back({"f2", "robot", {}, {0, 5, 0}, {0, 5, 0}});
  plan::PlanAction go{0, "(goto f1 a b ti)", "goto", 0.0, 4.0, {}, "", ""};
  go.motions.push_back({"f1", "f1", {}, {{0, 0, 0, 0}, {2, 2, 0, 0}, {4, 4, 0, 0}}});
  plan.actions.push_back(go);
  return plan;
}

// Waits (up to kWait) until the bridge's request reader has matched a writer.
void waitForRequestPublisher(const Ros2Bridge& bridge) {
  for (auto until = std::chrono::steady_clock::now() + kWait;
       bridge.requestPublishers() == 0 && std::chrono::steady_clock::now() < until;) {
    std::this_thread::sleep_for(5ms);
  }
}

// Waits (up to kWait) until `writer` has matched a reader.
void waitForMatch(fdds::DataWriter* writer) {
  for (auto until = std::chrono::steady_clock::now() + kWait; std::chrono::steady_clock::now() < until;) {
    fdds::PublicationMatchedStatus status;
    writer->get_publication_matched_status(status);
    if (status.current_count > 0) break;
    std::this_thread::sleep_for(5ms);
  }
}

// The plan requests the bridge hands to its handler.
class RequestInbox {
 public:
  explicit RequestInbox(Ros2Bridge& bridge) {
    bridge.onPlanRequest([this](const PlanRequestMsg& request) {
      std::lock_guard lock(mutex_);
      received_.push_back(request);
      cv_.notify_all();
    });
  }
  // The first request received (waits up to kWait).
  std::optional<PlanRequestMsg> first() {
    std::unique_lock lock(mutex_);
    if (!cv_.wait_for(lock, kWait, [&] { return !received_.empty(); })) return std::nullopt;
    return received_[0];
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<PlanRequestMsg> received_;
};

class Ros2BridgeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    transport::TransportOptions options;
    options.domain_id = privateDomain();
    auto bridge = Ros2Bridge::create(options, "ros2_bridge_test");
    ASSERT_TRUE(bridge.isOk()) << bridge.status().message();
    bridge_ = std::move(*bridge);
    peer_ = std::make_unique<Peer>(privateDomain());
  }
  void TearDown() override {
    bridge_.reset();
    peer_.reset();
  }
  std::unique_ptr<Ros2Bridge> bridge_;
  std::unique_ptr<Peer> peer_;
};

TEST_F(Ros2BridgeTest, WriterTypeNamesOnTheWireAreRos2Names) {
  ASSERT_TRUE(bridge_->publishPlan(smallPlan()).isOk());
  EXPECT_EQ(peer_->remoteWriterType("rt/asymov/f1/path"), "nav_msgs::msg::dds_::Path_");
  EXPECT_EQ(peer_->remoteWriterType("rt/asymov/f2/path"), "nav_msgs::msg::dds_::Path_");
  EXPECT_EQ(peer_->remoteWriterType(kPlanMarkersTopic), "visualization_msgs::msg::dds_::MarkerArray_");
  EXPECT_EQ(peer_->remoteWriterType(kSceneMarkersTopic), "visualization_msgs::msg::dds_::MarkerArray_");
  EXPECT_EQ(peer_->remoteWriterType(kPlanResultTopic), "asymov_msgs::msg::dds_::PlanResult_");
  EXPECT_EQ(peer_->remoteWriterType(kPlanProgressTopic), "asymov_msgs::msg::dds_::PlanProgress_");
  EXPECT_EQ(bridge_->pathTopics(), (std::vector<std::string>{"rt/asymov/f1/path", "rt/asymov/f2/path"}));
}

TEST_F(Ros2BridgeTest, LateJoinersGetTheLastPlanAndScene) {
  geometry::Scene scene;
  scene.regions.push_back({"goal", 1, 2, 1, 2});
  ASSERT_TRUE(bridge_->publishScene(scene).isOk());
  plan::PlanFile old_plan = smallPlan();
  old_plan.actions[0].motions[0].waypoints.pop_back();
  ASSERT_TRUE(bridge_->publishPlan(old_plan).isOk());
  ASSERT_TRUE(bridge_->publishPlan(smallPlan()).isOk());
  // Readers created after the writes, as RViz 2 subscribing late: TRANSIENT_LOCAL, depth 1 = last only.
  Collector<nav_msgs::msg::PathPubSubType> path(*peer_, "rt/asymov/f1/path",
                                                internal::Latching::kTransientLocal);
  Collector<visualization_msgs::msg::MarkerArrayPubSubType> plan_markers(*peer_, kPlanMarkersTopic,
                                                                         internal::Latching::kTransientLocal);
  Collector<visualization_msgs::msg::MarkerArrayPubSubType> scene_markers(
      *peer_, kSceneMarkersTopic, internal::Latching::kTransientLocal);
  auto paths = path.waitFor(1);
  ASSERT_EQ(paths.size(), 1U);
  EXPECT_EQ(paths[0].header().frame_id(), "map");
  ASSERT_EQ(paths[0].poses().size(), 3U);  // the newer plan
  EXPECT_DOUBLE_EQ(paths[0].poses()[2].pose().position().x(), 4.0);
  // ROS time: the header is the plan's start (the wall clock at publication), each pose that plus
  // its plan time.
  const auto start = internal::nanosecondsOf(paths[0].header().stamp());
  EXPECT_NEAR(static_cast<double>(internal::wallClockNanoseconds() - start) * 1e-9, 0.0, 60.0);
  EXPECT_EQ(internal::nanosecondsOf(paths[0].poses()[2].header().stamp()) - start, 4'000'000'000);
  EXPECT_EQ(internal::fromDds("f1", paths[0]).poses.back().t, 4.0);
  auto markers = plan_markers.waitFor(1);
  ASSERT_EQ(markers.size(), 1U);
  ASSERT_GE(markers[0].markers().size(), 3U);  // DELETEALL + two LINE_STRIPs
  EXPECT_EQ(markers[0].markers()[1].type(), visualization_msgs::msg::Marker_Constants::LINE_STRIP);
  EXPECT_EQ(markers[0].markers()[1].points().size(), 3U);
  auto scenes = scene_markers.waitFor(1);
  ASSERT_EQ(scenes.size(), 1U);
  ASSERT_EQ(scenes[0].markers().size(), 2U);
  EXPECT_EQ(scenes[0].markers()[1].ns(), "regions");
}

// The node graph: ros_discovery_info says this participant is the ROS 2 node /asymov/asymov_bridge
// with its request reader and its writers, and says it again when a path writer is added.
TEST_F(Ros2BridgeTest, TheBridgeIsANodeOfTheRos2Graph) {
  Collector<rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType> graph(
      *peer_, kDiscoveryInfoTopic, internal::Latching::kTransientLocal);
  auto first = graph.waitFor(1);
  ASSERT_GE(first.size(), 1U);
  const auto& info = first.back();
  const auto guid = bridge_->participant()->get()->guid();
  EXPECT_EQ(std::memcmp(info.gid().data().data(), guid.guidPrefix.value, 12), 0);
  ASSERT_EQ(info.node_entities_info_seq().size(), 1U);
  const auto& node = info.node_entities_info_seq()[0];
  EXPECT_EQ(node.node_namespace(), "/asymov");
  EXPECT_EQ(node.node_name(), "asymov_bridge");
  EXPECT_EQ(node.reader_gid_seq().size(), 1U);
  EXPECT_EQ(node.writer_gid_seq().size(), 4U);  // scene and plan markers, progress, result
  for (const auto& gid : node.writer_gid_seq())
    EXPECT_EQ(std::memcmp(gid.data().data(), guid.guidPrefix.value, 12), 0)
        << "a writer of another participant";
  ASSERT_TRUE(bridge_->publishPlan(smallPlan()).isOk());  // two path writers more
  auto again = graph.waitFor(first.size() + 2);
  ASSERT_GE(again.size(), first.size() + 1);
  EXPECT_EQ(again.back().node_entities_info_seq()[0].writer_gid_seq().size(), 6U);
}

// --ros-namespace and --frame-id: every topic under the namespace, every pose in the frame.
TEST(Ros2Options, NamespaceAndFrameAreCheckedAndUsed) {
  Ros2Options options;
  options.ros_namespace = "/fleet_a/asymov";
  options.frame_id = "warehouse";
  auto checked = checkRos2Options(options);
  ASSERT_TRUE(checked.isOk()) << checked.status().toString();
  EXPECT_EQ(checked->ros_namespace, "fleet_a/asymov");
  const Ros2Topics topics(checked->ros_namespace);
  EXPECT_EQ(topics.plan_request, "rt/fleet_a/asymov/plan_request");
  EXPECT_EQ(topics.robotPath("f-1"), "rt/fleet_a/asymov/f_1/path");
  for (const char* bad : {"", "a//b", "a/", "1a", "a b", "a-b"}) {
    Ros2Options o;
    o.ros_namespace = bad;
    EXPECT_FALSE(checkRos2Options(o).isOk()) << bad;
  }
  Ros2Options spaced;
  spaced.frame_id = "my frame";
  EXPECT_FALSE(checkRos2Options(spaced).isOk());
  transport::TransportOptions transport;
  transport.domain_id = privateDomain();
  auto bridge = Ros2Bridge::create(transport, "ros2_options_test", *checked);
  ASSERT_TRUE(bridge.isOk()) << bridge.status().toString();
  Peer peer(privateDomain());
  Collector<nav_msgs::msg::PathPubSubType> path(peer, "rt/fleet_a/asymov/f1/path",
                                                internal::Latching::kTransientLocal);
  ASSERT_TRUE((*bridge)->publishPlan(smallPlan()).isOk());
  auto got = path.waitFor(1);
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].header().frame_id(), "warehouse");
  EXPECT_EQ(got[0].poses()[0].header().frame_id(), "warehouse");
}

TEST_F(Ros2BridgeTest, ANewSceneResetsPathsAndClearsPlanMarkers) {
  ASSERT_TRUE(bridge_->publishPlan(smallPlan()).isOk());
  geometry::Scene scene;
  geometry::RobotModel f1;
  f1.name = "f1";
  f1.initial = {7, 8, 0};
  scene.robots.push_back(f1);
  ASSERT_TRUE(bridge_->publishScene(scene).isOk());
  Collector<nav_msgs::msg::PathPubSubType> path(*peer_, "rt/asymov/f1/path",
                                                internal::Latching::kTransientLocal);
  Collector<visualization_msgs::msg::MarkerArrayPubSubType> plan_markers(*peer_, kPlanMarkersTopic,
                                                                         internal::Latching::kTransientLocal);
  auto paths = path.waitFor(1);
  ASSERT_EQ(paths.size(), 1U);
  ASSERT_EQ(paths[0].poses().size(), 1U);
  EXPECT_DOUBLE_EQ(paths[0].poses()[0].pose().position().x(), 7.0);
  auto markers = plan_markers.waitFor(1);
  ASSERT_EQ(markers.size(), 1U);
  ASSERT_EQ(markers[0].markers().size(), 1U);
  EXPECT_EQ(markers[0].markers()[0].action(), visualization_msgs::msg::Marker_Constants::DELETEALL);
}

TEST_F(Ros2BridgeTest, ResultTopicIsVolatile) {
  // A reader asking for TRANSIENT_LOCAL cannot match a VOLATILE writer: Fast DDS reports the
  // incompatible durability instead of matching.
  Collector<asymov_msgs::msg::PlanResultPubSubType> latched(*peer_, kPlanResultTopic,
                                                            internal::Latching::kTransientLocal);
  fdds::RequestedIncompatibleQosStatus status;
  for (auto until = std::chrono::steady_clock::now() + kWait; std::chrono::steady_clock::now() < until;) {
    latched.reader()->get_requested_incompatible_qos_status(status);
    if (status.total_count > 0) break;
    std::this_thread::sleep_for(5ms);
  }
  EXPECT_GT(status.total_count, 0);
  EXPECT_EQ(status.last_policy_id, fdds::DURABILITY_QOS_POLICY_ID);
  EXPECT_EQ(bridge_->resultSubscribers(), 0);
}

// A result written once "a" reader is matched can still miss the requester's own reader (another
// node's, or that of a node that exited and is not unmatched yet, satisfies the count):
// waitForRequester waits for a result reader of the participant that sent the request.
TEST_F(Ros2BridgeTest, WaitForRequesterWaitsForTheRequestersOwnReader) {
  RequestInbox inbox(*bridge_);
  Collector<asymov_msgs::msg::PlanResultPubSubType> bystander(*peer_, kPlanResultTopic,
                                                              internal::Latching::kVolatile);
  ASSERT_TRUE(bridge_->waitForResultSubscribers(1, Deadline::in(kWait)));
  Peer requester(privateDomain());
  auto* writer = requester.publisher()->create_datawriter(
      requester.topic<asymov_msgs::msg::PlanRequestPubSubType>(kPlanRequestTopic),
      internal::rosWriterQos(internal::Latching::kVolatile));
  ASSERT_NE(writer, nullptr);
  waitForRequestPublisher(*bridge_);
  waitForMatch(writer);
  asymov_msgs::msg::PlanRequest request;
  request.correlation_id("from-requester");
  ASSERT_TRUE(writer->write(&request));
  auto first = inbox.first();
  ASSERT_TRUE(first.has_value());
  PlanRequestMsg got = *first;
  EXPECT_EQ(got.requester.size(), 24U);
  EXPECT_FALSE(bridge_->waitForRequester(got, Deadline::in(300ms)));  // only the bystander's reader
  Collector<asymov_msgs::msg::PlanResultPubSubType> own(requester, kPlanResultTopic,
                                                        internal::Latching::kVolatile);
  EXPECT_TRUE(bridge_->waitForRequester(got, Deadline::in(kWait)));
  PlanRequestMsg unknown = got;
  unknown.requester.clear();  // no known requester: any reader
  EXPECT_TRUE(bridge_->waitForRequester(unknown, Deadline::in(kWait)));
}

TEST_F(Ros2BridgeTest, RequestsReachTheHandlerAndResultsReachRosReaders) {
  RequestInbox inbox(*bridge_);
  Collector<asymov_msgs::msg::PlanResultPubSubType> results(*peer_, kPlanResultTopic,
                                                            internal::Latching::kVolatile);
  auto* writer = peer_->publisher()->create_datawriter(
      peer_->topic<asymov_msgs::msg::PlanRequestPubSubType>(kPlanRequestTopic),
      internal::rosWriterQos(internal::Latching::kVolatile));
  ASSERT_NE(writer, nullptr);
  ASSERT_TRUE(results.waitMatched());
  waitForRequestPublisher(*bridge_);
  ASSERT_EQ(bridge_->requestPublishers(), 1);
  // Both sides of both topics matched (each side discovers the other on its own schedule).
  ASSERT_TRUE(bridge_->waitForResultSubscribers(1, Deadline::in(kWait)));
  waitForMatch(writer);
  EXPECT_EQ(bridge_->resultSubscribers(), 1);

  asymov_msgs::msg::PlanRequest request;
  request.correlation_id("ros-node-1");
  request.scene_yaml("bounds: [0, 1, 0, 1]\n");
  request.scene_file_name("scene.yaml");
  request.domain_pddl(std::string(100000, 'd'));  // larger than one UDP datagram
  request.domain_file_name("domain.pddl");
  request.problem_pddl("(define (problem p))");
  request.problem_file_name("problem.pddl");
  request.seed(7);
  request.time_limit(2.5);
  ASSERT_TRUE(writer->write(&request));
  {
    auto first = inbox.first();
    ASSERT_TRUE(first.has_value());
    PlanRequestMsg received = *first;
    EXPECT_EQ(received.requester.size(), 24U);  // the peer's GUID prefix
    received.requester.clear();
    EXPECT_EQ(received,
              (PlanRequestMsg{"ros-node-1", "bounds: [0, 1, 0, 1]\n", "scene.yaml", std::string(100000, 'd'),
                              "domain.pddl", "(define (problem p))", "problem.pddl", 7, 2.5, ""}));
  }

  PlanResultMsg result = solvedResult("ros-node-1", smallPlan());
  ASSERT_TRUE(bridge_->publishResult(result).isOk());
  EXPECT_TRUE(bridge_->waitForAcknowledgments(Deadline::in(kWait)));
  auto got = results.waitFor(1);
  ASSERT_EQ(got.size(), 1U);
  EXPECT_EQ(got[0].correlation_id(), "ros-node-1");
  EXPECT_EQ(got[0].exit_code(), 0);
  EXPECT_EQ(got[0].plan_json(), result.plan_json);
  ASSERT_EQ(got[0].robot_names().size(), 2U);
  EXPECT_EQ(got[0].robot_names()[0], "f1");
  ASSERT_EQ(got[0].paths().size(), 2U);
  EXPECT_EQ(got[0].paths()[0].poses().size(), 3U);
  EXPECT_EQ(got[0].paths()[1].header().frame_id(), "map");
  peer_->publisher()->delete_datawriter(writer);
}

}  // namespace
}  // namespace asymov::ros2

namespace asymov::ros2 {
namespace {

// The reply side of a ROS 2 client as rmw_fastrtps_cpp writes it: every reply with its related
// sample identity.
class ReplyReader : public fdds::DataReaderListener {
 public:
  ReplyReader(Peer& peer, const std::string& topic) : peer_(peer) {
    reader_ = peer.subscriber()->create_datareader(
        peer.topic<asymov_msgs::srv::ValidatePlan_ResponsePubSubType>(topic),
        internal::rosReaderQos(internal::Latching::kVolatile), this, fdds::StatusMask::data_available());
  }
  ~ReplyReader() override {
    reader_->set_listener(nullptr);
    peer_.subscriber()->delete_datareader(reader_);
  }
  void on_data_available(fdds::DataReader* reader) override {
    asymov_msgs::srv::ValidatePlan_Response sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard lock(mutex_);
      replies_.emplace_back(sample, info.related_sample_identity);
      changed_.notify_all();
    }
  }
  // The reply whose related sample identity is `request` (waits up to kWait).
  std::optional<asymov_msgs::srv::ValidatePlan_Response> replyTo(
      const eprosima::fastrtps::rtps::SampleIdentity& request) {
    std::unique_lock lock(mutex_);
    std::optional<asymov_msgs::srv::ValidatePlan_Response> found;
    changed_.wait_for(lock, kWait, [&] {
      for (const auto& [reply, related] : replies_)
        if (related == request) found = reply;
      return found.has_value();
    });
    return found;
  }
  fdds::DataReader* reader() const { return reader_; }

 private:
  Peer& peer_;
  fdds::DataReader* reader_ = nullptr;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::pair<asymov_msgs::srv::ValidatePlan_Response, eprosima::fastrtps::rtps::SampleIdentity>>
      replies_;
};

// asymov_msgs/srv/ValidatePlan answered as a ROS 2 service of rmw_fastrtps: a client written to its
// conventions (rq/…Request, rr/…Reply, the reply reader's GUID in the request's related sample
// identity) gets, for each request, the reply whose related sample identity names that request.
TEST(ValidatePlanServiceTest, AnswersAsAnRmwFastrtpsServiceDoes) {
  transport::TransportOptions options;
  options.domain_id = privateDomain();
  auto participant = transport::ParticipantFactory::create(options, "validate_plan_test");
  ASSERT_TRUE(participant.isOk()) << participant.status().toString();
  auto service = ValidatePlanService::create(*participant);
  ASSERT_TRUE(service.isOk()) << service.status().toString();
  EXPECT_EQ(serviceRequestTopic("asymov", kValidatePlanService), "rq/asymov/validate_planRequest");

  Peer peer(privateDomain());
  EXPECT_EQ(peer.remoteWriterType("rr/asymov/validate_planReply"),
            "asymov_msgs::srv::dds_::ValidatePlan_Response_");
  ReplyReader replies(peer, "rr/asymov/validate_planReply");
  ASSERT_NE(replies.reader(), nullptr);
  fdds::DataWriter* requests = peer.publisher()->create_datawriter(
      peer.topic<asymov_msgs::srv::ValidatePlan_RequestPubSubType>("rq/asymov/validate_planRequest"),
      internal::rosWriterQos(internal::Latching::kVolatile));
  ASSERT_NE(requests, nullptr);
  for (auto until = std::chrono::steady_clock::now() + kWait; std::chrono::steady_clock::now() < until;) {
    fdds::PublicationMatchedStatus pub;
    requests->get_publication_matched_status(pub);
    fdds::SubscriptionMatchedStatus sub;
    replies.reader()->get_subscription_matched_status(sub);
    if (pub.current_count > 0 && sub.current_count > 0) break;
    std::this_thread::sleep_for(5ms);
  }
  auto send = [&](const std::string& plan_json) {
    asymov_msgs::srv::ValidatePlan_Request request;
    request.plan_json(plan_json);
    eprosima::fastrtps::rtps::WriteParams params;
    params.related_sample_identity().writer_guid(replies.reader()->guid());
    EXPECT_TRUE(requests->write(&request, params));
    // The reply names the request by its sequence number and the client's reply reader.
    auto expected = params.sample_identity();
    expected.writer_guid(replies.reader()->guid());
    return expected;
  };
  plan::PlanFile good = plan::testing::makeRoomPlan(true);
  plan::PlanFile teleport = good;
  auto go = std::find_if(teleport.actions.begin(), teleport.actions.end(),
                         [](const plan::PlanAction& a) { return !a.motions.empty(); });
  ASSERT_NE(go, teleport.actions.end());
  go->motions[0].waypoints[0].x += 3.0;  // the robot jumps 3 m at the start of its motion
  const auto a = send(plan::planToJson(good).dump());
  const auto b = send(plan::planToJson(teleport).dump());
  const auto c = send("{not json");
  auto valid = replies.replyTo(a);
  ASSERT_TRUE(valid.has_value());
  EXPECT_TRUE(valid->valid()) << valid->report();
  EXPECT_EQ(valid->exit_code(), 0);
  auto invalid = replies.replyTo(b);
  ASSERT_TRUE(invalid.has_value());
  EXPECT_FALSE(invalid->valid());
  EXPECT_EQ(invalid->exit_code(), 12);
  EXPECT_FALSE(invalid->report().empty());
  auto garbage = replies.replyTo(c);
  ASSERT_TRUE(garbage.has_value());
  EXPECT_EQ(garbage->exit_code(), 30);
  (void)peer.publisher()->delete_datawriter(requests);
}

}  // namespace
}  // namespace asymov::ros2
