// PlanActionServer: asymov_msgs/action/Plan with rmw_fastrtps's conventions and rcl_action's rules.
#include "asymov/ros2/plan_action_server.h"

#include <action_msgs/msg/GoalStatusArrayPubSubTypes.h>
#include <action_msgs/srv/CancelGoal_RequestPubSubTypes.h>
#include <action_msgs/srv/CancelGoal_ResponsePubSubTypes.h>
#include <asymov_msgs/action/Plan_FeedbackMessagePubSubTypes.h>
#include <asymov_msgs/action/Plan_GetResult_RequestPubSubTypes.h>
#include <asymov_msgs/action/Plan_GetResult_ResponsePubSubTypes.h>
#include <asymov_msgs/action/Plan_SendGoal_RequestPubSubTypes.h>
#include <asymov_msgs/action/Plan_SendGoal_ResponsePubSubTypes.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "asymov/core/exit_codes.h"
#include "internal/dds_conversions.h"
#include "internal/hex.h"
#include "internal/ros_service.h"

namespace asymov::ros2 {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

std::string goalIdHex(const GoalId& id) { return internal::hexOf(id.data(), id.size()); }

namespace internal {

using SendGoalService = RosService<asymov_msgs::action::Plan_SendGoal_RequestPubSubType,
                                   asymov_msgs::action::Plan_SendGoal_ResponsePubSubType>;
using CancelGoalService = RosService<action_msgs::srv::CancelGoal_RequestPubSubType,
                                     action_msgs::srv::CancelGoal_ResponsePubSubType>;
using GetResultService = RosService<asymov_msgs::action::Plan_GetResult_RequestPubSubType,
                                    asymov_msgs::action::Plan_GetResult_ResponsePubSubType>;

// rcl_action's defaults: results are kept 15 minutes after a goal ends.
constexpr std::chrono::minutes kResultTimeout{15};
constexpr std::size_t kMaxFinishedGoals = 64;

struct Goal {
  action_msgs::msg::GoalInfo info;
  std::int8_t status = goal_status::kAccepted;
  CancelToken cancel;
  PlanRequestMsg request;
  std::optional<asymov_msgs::action::Plan_GetResult_Response> result;  // once it ended
  std::vector<rtps::SampleIdentity> waiting;                           // get_result requests
  std::chrono::steady_clock::time_point ended;
};

bool terminal(std::int8_t status) {
  return status == goal_status::kSucceeded || status == goal_status::kCanceled ||
         status == goal_status::kAborted;
}

struct PlanActionImpl {
  std::shared_ptr<transport::Participant> participant;
  Ros2Options options;
  PlanGoalExecutor execute;
  std::unique_ptr<SendGoalService> send_goal;
  std::unique_ptr<CancelGoalService> cancel_goal;
  std::unique_ptr<GetResultService> get_result;
  fdds::DataWriter* feedback = nullptr;
  fdds::DataWriter* status = nullptr;

  mutable std::mutex mutex;
  std::condition_variable changed;
  std::map<GoalId, Goal> goals;
  std::deque<GoalId> queue;  // accepted, not started
  bool stopping = false;
  PlanActionStats stats;
  std::thread executor;

  ~PlanActionImpl() {
    // Services first: no request callback runs once they are gone.
    send_goal.reset();
    cancel_goal.reset();
    get_result.reset();
    if (feedback != nullptr) participant->publisher()->delete_datawriter(feedback);
    if (status != nullptr) participant->publisher()->delete_datawriter(status);
  }

  static GoalId idOf(const unique_identifier_msgs::msg::UUID& uuid) { return uuid.uuid(); }

  // Publishes every kept goal's status. Under `mutex`.
  void publishStatusLocked() {
    action_msgs::msg::GoalStatusArray array;
    for (const auto& [id, goal] : goals) {
      action_msgs::msg::GoalStatus s;
      s.goal_info(goal.info);
      s.status(goal.status);
      array.status_list().push_back(std::move(s));
    }
    if (!status->write(&array)) spdlog::warn("ros2: plan action status not written");
  }

  // Drops finished goals past the result timeout, and the oldest beyond kMaxFinishedGoals. Under `mutex`.
  void pruneLocked() {
    const auto now = std::chrono::steady_clock::now();
    std::vector<std::pair<std::chrono::steady_clock::time_point, GoalId>> finished;
    for (auto it = goals.begin(); it != goals.end();) {
      if (terminal(it->second.status) && now - it->second.ended > kResultTimeout) {
        it = goals.erase(it);
        continue;
      }
      if (terminal(it->second.status)) finished.emplace_back(it->second.ended, it->first);
      ++it;
    }
    if (finished.size() <= kMaxFinishedGoals) return;
    std::sort(finished.begin(), finished.end());
    for (std::size_t i = 0; i + kMaxFinishedGoals < finished.size(); ++i) goals.erase(finished[i].second);
  }

  void onSendGoal(asymov_msgs::action::Plan_SendGoal_Request&& request,
                  const rtps::SampleIdentity& reply_to) {
    asymov_msgs::action::Plan_SendGoal_Response response;
    const GoalId id = idOf(request.goal_id());
    const auto now = rosTimeOfNanoseconds(wallClockNanoseconds());
    {
      std::lock_guard lock(mutex);
      pruneLocked();
      // rcl_action refuses a goal id it already has; a stopping server takes nothing.
      const bool accept = !stopping && goals.count(id) == 0;
      response.accepted(accept);
      response.stamp(now);
      if (accept) {
        Goal goal;
        goal.info.goal_id(request.goal_id());
        goal.info.stamp(now);
        goal.request = fromDds(request.goal(), "goal-" + goalIdHex(id));
        goals.emplace(id, std::move(goal));
        queue.push_back(id);
        ++stats.accepted;
      }
      // The answer before the status that lists the goal (rclcpp_action's order).
      if (!send_goal->reply(reply_to, response)) spdlog::warn("ros2: send_goal reply not written");
      if (accept) publishStatusLocked();
    }
    if (response.accepted()) {
      spdlog::info("ros2: plan action goal {} accepted", goalIdHex(id));
      changed.notify_all();
    }
  }

  void onCancelGoal(action_msgs::srv::CancelGoal_Request&& request, const rtps::SampleIdentity& reply_to) {
    action_msgs::srv::CancelGoal_Response response;
    response.return_code(cancel_code::kNone);
    const GoalId id = idOf(request.goal_info().goal_id());
    const bool any_id = id == GoalId{};
    const auto& stamp = request.goal_info().stamp();
    const bool any_time = stamp.sec() == 0 && stamp.nanosec() == 0;
    const std::int64_t before_ns = nanosecondsOf(stamp);
    std::lock_guard lock(mutex);
    bool named_found = false, named_terminal = false;
    for (auto& [goal_id, goal] : goals) {
      const bool named = !any_id && goal_id == id;
      const bool by_time = !any_time && nanosecondsOf(goal.info.stamp()) <= before_ns;
      const bool all = any_id && any_time;
      if (!(named || by_time || all)) continue;
      if (named) named_found = true;
      if (terminal(goal.status)) {
        if (named) named_terminal = true;
        continue;
      }
      if (goal.status != goal_status::kCanceling) {
        goal.status = goal_status::kCanceling;
        goal.cancel.cancel();
      }
      response.goals_canceling().push_back(goal.info);
    }
    if (response.goals_canceling().empty()) {
      if (!any_id && !named_found)
        response.return_code(cancel_code::kUnknownGoalId);
      else if (named_terminal)
        response.return_code(cancel_code::kGoalTerminated);
      else
        response.return_code(cancel_code::kRejected);
    }
    if (!cancel_goal->reply(reply_to, response)) spdlog::warn("ros2: cancel_goal reply not written");
    if (!response.goals_canceling().empty()) {
      publishStatusLocked();
      spdlog::info("ros2: plan action: {} goal(s) canceling", response.goals_canceling().size());
    }
  }

  void onGetResult(asymov_msgs::action::Plan_GetResult_Request&& request,
                   const rtps::SampleIdentity& reply_to) {
    std::lock_guard lock(mutex);
    auto it = goals.find(idOf(request.goal_id()));
    if (it == goals.end()) {
      asymov_msgs::action::Plan_GetResult_Response unknown;
      unknown.status(goal_status::kUnknown);
      if (!get_result->reply(reply_to, unknown)) spdlog::warn("ros2: get_result reply not written");
      return;
    }
    if (it->second.result) {
      if (!get_result->reply(reply_to, *it->second.result))
        spdlog::warn("ros2: get_result reply not written");
      return;
    }
    it->second.waiting.push_back(reply_to);  // answered when the goal ends
  }

  // Ends a goal with `status` and `result`: stored, status published, waiting clients answered.
  void finish(const GoalId& id, std::int8_t status, const PlanResultMsg& result) {
    asymov_msgs::action::Plan_GetResult_Response response;
    response.status(status);
    response.result(toActionResult(result, Stamping{options.frame_id, wallClockNanoseconds()}));
    std::lock_guard lock(mutex);
    auto it = goals.find(id);
    if (it == goals.end()) return;
    Goal& goal = it->second;
    goal.status = status;
    goal.ended = std::chrono::steady_clock::now();
    if (status == goal_status::kSucceeded) ++stats.succeeded;
    if (status == goal_status::kCanceled) ++stats.canceled;
    if (status == goal_status::kAborted) ++stats.aborted;
    for (const auto& reply_to : goal.waiting)
      if (!get_result->reply(reply_to, response)) spdlog::warn("ros2: get_result reply not written");
    goal.waiting.clear();
    goal.result = std::move(response);
    publishStatusLocked();
  }

  void run() {
    while (true) {
      GoalId id;
      PlanRequestMsg request;
      CancelToken cancel;
      bool cancelled_before = false;
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return stopping || !queue.empty(); });
        if (stopping) return;
        id = queue.front();
        queue.pop_front();
        auto it = goals.find(id);
        if (it == goals.end()) continue;
        cancelled_before = it->second.status == goal_status::kCanceling;
        if (!cancelled_before) {
          it->second.status = goal_status::kExecuting;
          publishStatusLocked();
        }
        request = it->second.request;
        cancel = it->second.cancel;
      }
      if (cancelled_before) {
        PlanResultMsg none;
        none.correlation_id = request.correlation_id;
        none.exit_code = kExitTimeLimit;
        none.status = "cancelled before planning started";
        finish(id, goal_status::kCanceled, none);
        continue;
      }
      const unique_identifier_msgs::msg::UUID uuid = [&] {
        unique_identifier_msgs::msg::UUID u;
        u.uuid(id);
        return u;
      }();
      auto feedback_fn = [this, &uuid](const PlanProgressMsg& p) {
        asymov_msgs::action::Plan_FeedbackMessage message;
        message.goal_id(uuid);
        message.feedback().seconds(p.seconds);
        message.feedback().expansions(p.expansions);
        message.feedback().roadmap_nodes(p.roadmap_nodes);
        message.feedback().text(p.text);
        (void)feedback->write(&message);
      };
      PlanResultMsg result;
      try {
        result = execute(request, cancel, feedback_fn);
      } catch (const std::exception& e) {
        result.exit_code = kExitInternalError;
        result.status = std::string("internal error: ") + e.what();
      }
      bool canceling = false, server_stopping = false;
      {
        std::lock_guard lock(mutex);
        auto it = goals.find(id);
        canceling = it != goals.end() && it->second.status == goal_status::kCanceling;
        server_stopping = stopping;
      }
      std::int8_t status = result.exit_code == kExitSolved ? goal_status::kSucceeded : goal_status::kAborted;
      if (canceling && result.exit_code != kExitSolved) status = goal_status::kCanceled;
      if (server_stopping && result.exit_code != kExitSolved && !canceling) {
        result.status = "the action server stopped during the goal: " + result.status;
      }
      spdlog::info("ros2: plan action goal {} ended: status {} (exit {})", goalIdHex(id),
                   static_cast<int>(status), result.exit_code);
      finish(id, status, result);
    }
  }
};

}  // namespace internal

namespace {

template <typename PubSub>
StatusOr<fdds::DataWriter*> makeActionWriter(transport::Participant& participant,
                                             const std::string& topic_name, internal::Latching latching) {
  auto topic = participant.topic<PubSub>(topic_name);
  if (!topic.isOk()) return topic.status();
  fdds::DataWriter* writer =
      participant.publisher()->create_datawriter(*topic, internal::rosWriterQos(latching));
  if (writer == nullptr) return participant.endpointRefused(true, topic_name, "ros2: ");
  return writer;
}

}  // namespace

PlanActionServer::PlanActionServer(std::unique_ptr<internal::PlanActionImpl> impl) : impl_(std::move(impl)) {}

StatusOr<std::unique_ptr<PlanActionServer>> PlanActionServer::create(
    std::shared_ptr<transport::Participant> participant, PlanGoalExecutor execute, const Ros2Options& ros2) {
  if (participant == nullptr || participant->get() == nullptr)
    return invalidArgument("ros2: PlanActionServer::create needs a participant");
  if (!execute) return invalidArgument("ros2: PlanActionServer::create needs a goal executor");
  auto checked = checkRos2Options(ros2);
  if (!checked.isOk()) return checked.status();
  auto impl = std::make_unique<internal::PlanActionImpl>();
  auto* raw = impl.get();
  impl->participant = participant;
  impl->options = *checked;
  impl->execute = std::move(execute);
  const std::string base = checked->ros_namespace + "/" + kPlanAction + "/_action/";
  auto feedback = makeActionWriter<asymov_msgs::action::Plan_FeedbackMessagePubSubType>(
      *participant, "rt/" + base + "feedback", internal::Latching::kVolatile);
  if (!feedback.isOk()) return feedback.status();
  impl->feedback = *feedback;
  auto status = makeActionWriter<action_msgs::msg::GoalStatusArrayPubSubType>(
      *participant, "rt/" + base + "status", internal::Latching::kTransientLocal);
  if (!status.isOk()) return status.status();
  impl->status = *status;
  auto send_goal = internal::SendGoalService::create(
      participant, base + "send_goal", [raw](auto&& request, const rtps::SampleIdentity& reply_to) {
        raw->onSendGoal(std::move(request), reply_to);
      });
  if (!send_goal.isOk()) return send_goal.status();
  impl->send_goal = std::move(*send_goal);
  auto cancel_goal = internal::CancelGoalService::create(
      participant, base + "cancel_goal", [raw](auto&& request, const rtps::SampleIdentity& reply_to) {
        raw->onCancelGoal(std::move(request), reply_to);
      });
  if (!cancel_goal.isOk()) return cancel_goal.status();
  impl->cancel_goal = std::move(*cancel_goal);
  auto get_result = internal::GetResultService::create(
      participant, base + "get_result", [raw](auto&& request, const rtps::SampleIdentity& reply_to) {
        raw->onGetResult(std::move(request), reply_to);
      });
  if (!get_result.isOk()) return get_result.status();
  impl->get_result = std::move(*get_result);
  {
    std::lock_guard lock(impl->mutex);
    impl->publishStatusLocked();  // an empty list: late joiners learn the server has no goal
  }
  impl->executor = std::thread([raw] { raw->run(); });
  return std::unique_ptr<PlanActionServer>(new PlanActionServer(std::move(impl)));
}

PlanActionServer::~PlanActionServer() {
  auto& e = *impl_;
  std::vector<GoalId> queued;
  {
    std::lock_guard lock(e.mutex);
    e.stopping = true;
    for (auto& [id, goal] : e.goals)
      if (!internal::terminal(goal.status)) goal.cancel.cancel();
    queued.assign(e.queue.begin(), e.queue.end());
    e.queue.clear();
  }
  e.changed.notify_all();
  if (e.executor.joinable()) e.executor.join();
  for (const auto& id : queued) {
    PlanResultMsg none;
    none.exit_code = kExitUnavailable;
    none.status = "the action server stopped before the goal started";
    e.finish(id, goal_status::kAborted, none);
  }
}

PlanActionStats PlanActionServer::stats() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->stats;
}

std::vector<rtps::GUID_t> PlanActionServer::readers() const {
  return {impl_->send_goal->reader()->guid(), impl_->cancel_goal->reader()->guid(),
          impl_->get_result->reader()->guid()};
}

std::vector<rtps::GUID_t> PlanActionServer::writers() const {
  return {impl_->send_goal->writer()->guid(), impl_->cancel_goal->writer()->guid(),
          impl_->get_result->writer()->guid(), impl_->feedback->guid(), impl_->status->guid()};
}

}  // namespace asymov::ros2
