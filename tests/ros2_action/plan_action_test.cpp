// The ROS 2 action asymov_msgs/action/Plan of asymov-coordinator --ros2, driven by a client written
// to rmw_fastrtps_cpp's conventions as rclcpp_action uses them (plain Fast DDS here, no ROS 2):
// services rq|rr/asymov/plan/_action/{send_goal,get_result,cancel_goal}{Request,Reply} matched by
// the reply's related sample identity (our reply reader's GUID + the request's sequence number),
// topics rt/asymov/plan/_action/{feedback,status}. The coordinator is a real process; the plan in the
// result is checked again by the independent validator.
#include <action_msgs/msg/GoalStatusArrayPubSubTypes.h>
#include <action_msgs/srv/CancelGoal_RequestPubSubTypes.h>
#include <action_msgs/srv/CancelGoal_ResponsePubSubTypes.h>
#include <asymov_msgs/action/Plan_FeedbackMessagePubSubTypes.h>
#include <asymov_msgs/action/Plan_GetResult_RequestPubSubTypes.h>
#include <asymov_msgs/action/Plan_GetResult_ResponsePubSubTypes.h>
#include <asymov_msgs/action/Plan_SendGoal_RequestPubSubTypes.h>
#include <asymov_msgs/action/Plan_SendGoal_ResponsePubSubTypes.h>
#include <fastdds/rtps/common/WriteParams.h>
#include <gtest/gtest.h>
#include <rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h>
#include <unistd.h>

#include <condition_variable>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <vector>

#include "asymov/core/diagnostics.h"
#include "asymov/plan/plan_json.h"
#include "asymov/plan/plan_validator.h"
#include "child_process.h"
#include "private_domain.h"

namespace {

namespace fs = std::filesystem;
namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using asymov::transport::testing::ChildProcess;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr auto kMatch = 30s;
constexpr auto kPlan = 120s;
constexpr std::int8_t kSucceeded = 4, kCanceled = 5, kUnknown = 0;
constexpr std::int8_t kCancelNone = 0, kCancelUnknownGoal = 2, kCancelTerminated = 3;

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// ROS 2's default QoS (rmw_qos_profile_default / services_default): RELIABLE, VOLATILE, KEEP_LAST 10;
// the action status topic TRANSIENT_LOCAL, KEEP_LAST 1.
fdds::DataWriterQos writerQos() {
  fdds::DataWriterQos qos = fdds::DATAWRITER_QOS_DEFAULT;
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 10;
  return qos;
}
fdds::DataReaderQos readerQos(bool transient_local = false) {
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind =
      transient_local ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = transient_local ? 1 : 10;
  return qos;
}

class RosNode {
 public:
  explicit RosNode(std::uint32_t domain) {
    participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(
        domain, fdds::PARTICIPANT_QOS_DEFAULT);
    publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  }
  ~RosNode() {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  template <typename PubSub>
  fdds::Topic* topic(const std::string& name) {
    if (auto* found = participant_->find_topic(name, eprosima::fastrtps::Duration_t(0, 0))) return found;
    fdds::TypeSupport type(new PubSub());
    type.register_type(participant_);
    return participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  }
  fdds::Publisher* publisher() const { return publisher_; }
  fdds::Subscriber* subscriber() const { return subscriber_; }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
};

// One ROS 2 service client as rmw_fastrtps makes it.
template <typename ReqPubSub, typename RespPubSub>
class ServiceClient : public fdds::DataReaderListener {
 public:
  using Request = typename ReqPubSub::type;
  using Response = typename RespPubSub::type;

  ServiceClient(RosNode& node, const std::string& service) : node_(node) {
    reader_ = node.subscriber()->create_datareader(node.topic<RespPubSub>("rr/" + service + "Reply"),
                                                   readerQos(), this);
    writer_ =
        node.publisher()->create_datawriter(node.topic<ReqPubSub>("rq/" + service + "Request"), writerQos());
  }
  ~ServiceClient() override {
    reader_->set_listener(nullptr);
    node_.subscriber()->delete_datareader(reader_);
    node_.publisher()->delete_datawriter(writer_);
  }

  bool waitMatched(std::chrono::seconds timeout) const {
    for (auto until = Clock::now() + timeout; Clock::now() < until; std::this_thread::sleep_for(10ms)) {
      fdds::PublicationMatchedStatus pub;
      writer_->get_publication_matched_status(pub);
      fdds::SubscriptionMatchedStatus sub;
      reader_->get_subscription_matched_status(sub);
      if (pub.current_count > 0 && sub.current_count > 0) return true;
    }
    return false;
  }

  // Sends a request; the number that names its reply.
  std::int64_t send(Request& request) {
    rtps::WriteParams params;
    params.related_sample_identity().writer_guid(reader_->guid());
    EXPECT_TRUE(writer_->write(&request, params));
    return params.sample_identity().sequence_number().to64long();
  }

  std::optional<Response> reply(std::int64_t sequence, std::chrono::seconds timeout) {
    std::unique_lock lock(mutex_);
    if (!changed_.wait_for(lock, timeout, [&] { return replies_.count(sequence) > 0; })) return std::nullopt;
    return replies_[sequence];
  }
  std::optional<Response> call(Request& request, std::chrono::seconds timeout) {
    return reply(send(request), timeout);
  }

  void on_data_available(fdds::DataReader* reader) override {
    Response sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data || info.related_sample_identity.writer_guid() != reader_->guid()) continue;
      std::lock_guard lock(mutex_);
      replies_[info.related_sample_identity.sequence_number().to64long()] = sample;
      changed_.notify_all();
    }
  }

 private:
  using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;
  RosNode& node_;
  fdds::DataReader* reader_ = nullptr;
  fdds::DataWriter* writer_ = nullptr;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::int64_t, Response> replies_;
};

// Every sample of a topic.
template <typename PubSub>
class TopicLog : public fdds::DataReaderListener {
 public:
  using Sample = typename PubSub::type;
  TopicLog(RosNode& node, const std::string& topic, bool transient_local) : node_(node) {
    reader_ =
        node.subscriber()->create_datareader(node.topic<PubSub>(topic), readerQos(transient_local), this);
  }
  ~TopicLog() override {
    reader_->set_listener(nullptr);
    node_.subscriber()->delete_datareader(reader_);
  }
  void on_data_available(fdds::DataReader* reader) override {
    Sample sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard lock(mutex_);
      samples_.push_back(sample);
      changed_.notify_all();
    }
  }
  // Waits until `pred` holds for some sample received so far.
  template <typename Pred>
  bool waitFor(Pred pred, std::chrono::seconds timeout) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] {
      for (const auto& s : samples_)
        if (pred(s)) return true;
      return false;
    });
  }
  std::vector<Sample> samples() {
    std::lock_guard lock(mutex_);
    return samples_;
  }

 private:
  RosNode& node_;
  fdds::DataReader* reader_ = nullptr;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Sample> samples_;
};

using SendGoal = ServiceClient<asymov_msgs::action::Plan_SendGoal_RequestPubSubType,
                               asymov_msgs::action::Plan_SendGoal_ResponsePubSubType>;
using GetResult = ServiceClient<asymov_msgs::action::Plan_GetResult_RequestPubSubType,
                                asymov_msgs::action::Plan_GetResult_ResponsePubSubType>;
using CancelGoal = ServiceClient<action_msgs::srv::CancelGoal_RequestPubSubType,
                                 action_msgs::srv::CancelGoal_ResponsePubSubType>;
using Feedback = TopicLog<asymov_msgs::action::Plan_FeedbackMessagePubSubType>;
using StatusLog = TopicLog<action_msgs::msg::GoalStatusArrayPubSubType>;

unique_identifier_msgs::msg::UUID uuid(std::uint8_t tag) {
  unique_identifier_msgs::msg::UUID id;
  std::array<std::uint8_t, 16> bytes{};
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(tag + 17 * i + 1);
  id.uuid(bytes);
  return id;
}

bool statusIs(const action_msgs::msg::GoalStatusArray& array, const unique_identifier_msgs::msg::UUID& id,
              std::int8_t status) {
  for (const auto& s : array.status_list())
    if (s.goal_info().goal_id().uuid() == id.uuid() && s.status() == status) return true;
  return false;
}

class PlanActionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    domain_ = asymov::ros2::testing::privateDomainId();
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    work_ = fs::temp_directory_path() /
            ("asymov-plan-action-" + std::string(info->name()) + "-" + std::to_string(::getpid()));
    fs::remove_all(work_);
    fs::create_directories(work_ / "requests");
  }
  void TearDown() override {
    children_.clear();
    if (!HasFailure() && std::getenv("ASYMOV_KEEP_TEST_LOGS") == nullptr) fs::remove_all(work_);
  }

  ChildProcess& start(const std::string& binary, std::vector<std::string> args, const std::string& name) {
    args.insert(args.end(), {"--domain", std::to_string(domain_), "--transport", "udp-only"});
    children_.push_back(std::make_unique<ChildProcess>(binary, args, (work_ / (name + ".log")).string()));
    EXPECT_TRUE(children_.back()->waitForLog("READY", kMatch)) << children_.back()->log();
    return *children_.back();
  }

  asymov_msgs::action::Plan_SendGoal_Request goal(const std::string& problem, std::uint8_t tag) const {
    const fs::path dir = fs::path(ASYMOV_SOURCE_DIR) / "problems" / problem;
    asymov_msgs::action::Plan_SendGoal_Request request;
    request.goal_id(uuid(tag));
    auto& g = request.goal();
    g.scene_yaml(readText(dir / "scene.yaml"));
    g.scene_file_name("scene.yaml");
    g.domain_pddl(readText(dir / "domain.pddl"));
    g.domain_file_name("domain.pddl");
    g.problem_pddl(readText(dir / "problem.pddl"));
    g.problem_file_name("problem.pddl");
    g.seed(3);
    g.time_limit(60);
    return request;
  }

  std::uint32_t domain_ = 0;
  fs::path work_;
  std::vector<std::unique_ptr<ChildProcess>> children_;
};

// A goal is accepted, reports feedback while the search runs, ends SUCCEEDED in the status topic,
// and get_result (asked right after the acceptance, answered when the goal ends) carries the plan —
// valid for the independent validator — and each robot's path.
TEST_F(PlanActionTest, GoalSucceedsWithFeedbackAndAValidPlan) {
  auto& coordinator =
      start(ASYMOV_COORDINATOR,
            {"--embedded-roadmaps", "--ros2", "--work-dir", (work_ / "requests").string()}, "c");
  RosNode node(domain_);
  SendGoal send_goal(node, "asymov/plan/_action/send_goal");
  GetResult get_result(node, "asymov/plan/_action/get_result");
  Feedback feedback(node, "rt/asymov/plan/_action/feedback", false);
  StatusLog status(node, "rt/asymov/plan/_action/status", true);
  ASSERT_TRUE(send_goal.waitMatched(kMatch) && get_result.waitMatched(kMatch)) << coordinator.log();

  auto request = goal("b1", 1);
  auto accepted = send_goal.call(request, kMatch);
  ASSERT_TRUE(accepted.has_value()) << coordinator.log();
  EXPECT_TRUE(accepted->accepted());
  EXPECT_GT(accepted->stamp().sec(), 1'700'000'000);  // ROS time: the wall clock
  asymov_msgs::action::Plan_GetResult_Request ask;
  ask.goal_id(request.goal_id());
  auto result = get_result.call(ask, kPlan);
  ASSERT_TRUE(result.has_value()) << coordinator.log();
  EXPECT_EQ(result->status(), kSucceeded) << result->result().status();
  const auto& r = result->result();
  EXPECT_EQ(r.exit_code(), 0) << r.status() << r.diagnostics();
  ASSERT_FALSE(r.plan_json().empty());
  asymov::Diagnostics diagnostics;
  auto plan = asymov::plan::planFromJson(nlohmann::json::parse(r.plan_json()), "action result", diagnostics);
  ASSERT_TRUE(plan.isOk()) << plan.status().toString() << diagnostics.toString();
  asymov::plan::ValidationOptions options;
  options.self_contained = true;
  options.check_symbolic = false;
  const auto report = asymov::plan::validatePlan(*plan, options);
  EXPECT_TRUE(report.valid) << report.toString();
  EXPECT_GE(plan->actions.size(), 12u);
  ASSERT_EQ(r.paths().size(), r.robot_names().size());
  ASSERT_GE(r.paths().size(), 2u);  // B1: two fork-lifts
  for (const auto& path : r.paths()) {
    EXPECT_EQ(path.header().frame_id(), "map");
    EXPECT_FALSE(path.poses().empty());
  }
  EXPECT_TRUE(
      status.waitFor([&](const auto& s) { return statusIs(s, request.goal_id(), kSucceeded); }, kMatch));
  EXPECT_TRUE(feedback.waitFor(
      [&](const auto& f) {
        return f.goal_id().uuid() == request.goal_id().uuid() && f.feedback().expansions() > 0;
      },
      kMatch));
  // The same goal id again is refused (rcl_action: ids are unique); the finished goal's result is
  // still there for a late asker.
  auto again = send_goal.call(request, kMatch);
  ASSERT_TRUE(again.has_value());
  EXPECT_FALSE(again->accepted());
  auto late = get_result.call(ask, kMatch);
  ASSERT_TRUE(late.has_value());
  EXPECT_EQ(late->status(), kSucceeded);
  EXPECT_EQ(late->result().plan_json(), r.plan_json());
}

// Cancel mid-search: a running goal (roadmaps grown slowly by a worker) and a queued one. Cancelling
// the first by id answers NONE with it in goals_canceling and ends it CANCELED; cancelling every goal
// ends the queued one CANCELED before it runs; an unknown id, and a finished goal, are answered as
// CancelGoal defines; get_result of an unknown goal says UNKNOWN at once.
TEST_F(PlanActionTest, CancelStopsARunningGoalAndAQueuedOne) {
  start(ASYMOV_ROADMAP_WORKER, {"--id", "w-" + std::to_string(::getpid()), "--grow-delay-ms", "3000"}, "w");
  auto& coordinator = start(
      ASYMOV_COORDINATOR, {"--min-workers", "1", "--ros2", "--work-dir", (work_ / "requests").string()}, "c");
  RosNode node(domain_);
  SendGoal send_goal(node, "asymov/plan/_action/send_goal");
  GetResult get_result(node, "asymov/plan/_action/get_result");
  CancelGoal cancel_goal(node, "asymov/plan/_action/cancel_goal");
  StatusLog status(node, "rt/asymov/plan/_action/status", true);
  Feedback feedback(node, "rt/asymov/plan/_action/feedback", false);
  ASSERT_TRUE(send_goal.waitMatched(kMatch) && get_result.waitMatched(kMatch) &&
              cancel_goal.waitMatched(kMatch))
      << coordinator.log();

  auto running = goal("b1", 10);
  auto queued = goal("b1", 20);
  for (auto* g : {&running, &queued}) {
    auto accepted = send_goal.call(*g, kMatch);
    ASSERT_TRUE(accepted.has_value() && accepted->accepted()) << coordinator.log();
  }
  constexpr std::int8_t kExecuting = 2;
  ASSERT_TRUE(
      status.waitFor([&](const auto& s) { return statusIs(s, running.goal_id(), kExecuting); }, kMatch))
      << coordinator.log();
  // Mid-search: once the search reports progress.
  ASSERT_TRUE(
      feedback.waitFor([&](const auto& f) { return f.goal_id().uuid() == running.goal_id().uuid(); }, kPlan))
      << coordinator.log();

  action_msgs::srv::CancelGoal_Request cancel;
  cancel.goal_info().goal_id(running.goal_id());
  auto canceling = cancel_goal.call(cancel, kMatch);
  ASSERT_TRUE(canceling.has_value());
  EXPECT_EQ(canceling->return_code(), kCancelNone);
  ASSERT_EQ(canceling->goals_canceling().size(), 1u);
  EXPECT_EQ(canceling->goals_canceling()[0].goal_id().uuid(), running.goal_id().uuid());

  action_msgs::srv::CancelGoal_Request all;  // zero id, zero stamp: every goal
  auto canceling_all = cancel_goal.call(all, kMatch);
  ASSERT_TRUE(canceling_all.has_value());
  EXPECT_EQ(canceling_all->return_code(), kCancelNone);
  EXPECT_GE(canceling_all->goals_canceling().size(), 1u);  // the queued one (and the first, still canceling)

  for (const auto* g : {&running, &queued}) {
    asymov_msgs::action::Plan_GetResult_Request ask;
    ask.goal_id(g->goal_id());
    auto result = get_result.call(ask, kPlan);
    ASSERT_TRUE(result.has_value()) << coordinator.log();
    EXPECT_EQ(result->status(), kCanceled) << result->result().status() << "\n" << coordinator.log();
    EXPECT_NE(result->result().exit_code(), 0);
    EXPECT_TRUE(result->result().plan_json().empty());
  }
  EXPECT_TRUE(status.waitFor(
      [&](const auto& s) {
        return statusIs(s, running.goal_id(), kCanceled) && statusIs(s, queued.goal_id(), kCanceled);
      },
      kMatch));

  action_msgs::srv::CancelGoal_Request unknown;
  unknown.goal_info().goal_id(uuid(99));
  auto no_such = cancel_goal.call(unknown, kMatch);
  ASSERT_TRUE(no_such.has_value());
  EXPECT_EQ(no_such->return_code(), kCancelUnknownGoal);
  auto finished = cancel_goal.call(cancel, kMatch);
  ASSERT_TRUE(finished.has_value());
  EXPECT_EQ(finished->return_code(), kCancelTerminated);
  asymov_msgs::action::Plan_GetResult_Request ask_unknown;
  ask_unknown.goal_id(uuid(99));
  auto unknown_result = get_result.call(ask_unknown, kMatch);
  ASSERT_TRUE(unknown_result.has_value());
  EXPECT_EQ(unknown_result->status(), kUnknown);
  EXPECT_TRUE(coordinator.waitForLog("goal(s) canceling", kMatch)) << coordinator.log();
}

// The ROS 2 graph: the coordinator and workers started with --ros2 are nodes on ros_discovery_info
// (what `ros2 node list` reads), one per process; the coordinator's node lists its service's and
// action's endpoints with the bridge's.
TEST_F(PlanActionTest, TheTeamAreNodesOfTheRos2Graph) {
  const std::string pid = std::to_string(::getpid());
  start(ASYMOV_ROADMAP_WORKER, {"--id", "w1-" + pid, "--ros2"}, "w1");
  start(ASYMOV_TASK_WORKER, {"--id", "t1-" + pid, "--ros2"}, "t1");
  auto& coordinator = start(ASYMOV_COORDINATOR, {"--min-workers", "1", "--ros2"}, "c");
  RosNode node(domain_);
  TopicLog<rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType> graph(node, "ros_discovery_info", true);
  auto has_node = [&](const std::string& name, std::size_t min_readers) {
    return graph.waitFor(
        [&](const rmw_dds_common::msg::ParticipantEntitiesInfo& info) {
          for (const auto& n : info.node_entities_info_seq())
            if (n.node_namespace() == "/asymov" && n.node_name() == name &&
                n.reader_gid_seq().size() >= min_readers)
              return true;
          return false;
        },
        kMatch);
  };
  // plan_request, validate_plan, send_goal, get_result, cancel_goal.
  EXPECT_TRUE(has_node("coordinator", 5)) << coordinator.log();
  EXPECT_TRUE(has_node("w1_" + pid, 0));
  EXPECT_TRUE(has_node("t1_" + pid, 0));
  EXPECT_TRUE(children_[0]->waitForLog("ROS 2 node w1_" + pid, kMatch)) << children_[0]->log();
}

}  // namespace
