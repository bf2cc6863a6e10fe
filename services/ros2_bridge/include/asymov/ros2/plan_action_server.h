// PlanActionServer: the ROS 2 action asymov_msgs/action/Plan (`ros2 action send_goal /asymov/plan
// asymov_msgs/action/Plan ...`, rclcpp_action / nav2 clients) over plain Fast DDS, with
// rmw_fastrtps_cpp's conventions (docs/ros2.md): the services rq|rr/<ns>/plan/_action/send_goal,
// get_result and cancel_goal (types asymov_msgs::action::dds_::Plan_SendGoal_Request_, ...,
// action_msgs::srv::dds_::CancelGoal_Request_), the topics rt/<ns>/plan/_action/feedback
// (Plan_FeedbackMessage_) and rt/<ns>/plan/_action/status (action_msgs GoalStatusArray_,
// TRANSIENT_LOCAL, KEEP_LAST 1), with rcl_action's semantics: a goal is accepted at once and queued
// (one runs at a time), get_result is answered when the goal ends, cancel follows CancelGoal's
// id/stamp rules, and finished goals' results are kept 15 minutes (at most 64 of them).
#pragma once

#include <fastdds/rtps/common/Guid.h>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/ros2/messages.h"
#include "asymov/ros2/topics.h"
#include "asymov/transport/participant.h"

namespace asymov::ros2 {

namespace internal {
struct PlanActionImpl;
}

// action_msgs/msg/GoalStatus values.
namespace goal_status {
inline constexpr std::int8_t kUnknown = 0;
inline constexpr std::int8_t kAccepted = 1;
inline constexpr std::int8_t kExecuting = 2;
inline constexpr std::int8_t kCanceling = 3;
inline constexpr std::int8_t kSucceeded = 4;
inline constexpr std::int8_t kCanceled = 5;
inline constexpr std::int8_t kAborted = 6;
}  // namespace goal_status

// action_msgs/srv/CancelGoal return codes.
namespace cancel_code {
inline constexpr std::int8_t kNone = 0;
inline constexpr std::int8_t kRejected = 1;
inline constexpr std::int8_t kUnknownGoalId = 2;
inline constexpr std::int8_t kGoalTerminated = 3;
}  // namespace cancel_code

inline constexpr const char* kPlanAction = "plan";

using GoalId = std::array<std::uint8_t, 16>;
// 32 lowercase hex digits.
std::string goalIdHex(const GoalId& id);

// Runs one goal: the request (correlation_id "goal-<hex id>"), a token cancelled when a client
// cancels the goal or the server stops, and a function publishing feedback. Returns the result
// (exit_code 0 = the goal succeeded; a cancelled goal's result is reported as CANCELED).
using PlanGoalExecutor =
    std::function<PlanResultMsg(const PlanRequestMsg& goal, const CancelToken& cancel,
                                const std::function<void(const PlanProgressMsg&)>& feedback)>;

struct PlanActionStats {
  std::size_t accepted = 0, succeeded = 0, canceled = 0, aborted = 0;
};

class PlanActionServer {
 public:
  static StatusOr<std::unique_ptr<PlanActionServer>> create(
      std::shared_ptr<transport::Participant> participant, PlanGoalExecutor execute,
      const Ros2Options& ros2 = {});
  ~PlanActionServer();  // cancels the running goal, aborts the queued ones, answers waiting clients
  PlanActionServer(const PlanActionServer&) = delete;
  PlanActionServer& operator=(const PlanActionServer&) = delete;

  PlanActionStats stats() const;
  // The GUIDs of its DDS readers and writers (for the node's entry in ros_discovery_info).
  std::vector<eprosima::fastrtps::rtps::GUID_t> readers() const;
  std::vector<eprosima::fastrtps::rtps::GUID_t> writers() const;

 private:
  explicit PlanActionServer(std::unique_ptr<internal::PlanActionImpl> impl);
  std::unique_ptr<internal::PlanActionImpl> impl_;
};

}  // namespace asymov::ros2
