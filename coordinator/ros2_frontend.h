// Ros2Frontend: asymov-coordinator --ros2. Creates the ROS 2 bridge (asymov::ros2::Ros2Bridge) on the
// coordinator's participant, publishes the scene and the plan of every finished request (whatever
// its source) for RViz 2, and serves ROS 2 nodes through the same CoordinatorService (one plan at a
// time): the action asymov_msgs/action/Plan (/<ns>/plan), the service asymov_msgs/srv/ValidatePlan,
// and asymov_msgs/PlanRequest on a topic, answered with asymov_msgs/PlanResult and progress.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "asymov/core/status.h"
#include "asymov/ros2/plan_action_server.h"
#include "asymov/ros2/ros2_bridge.h"
#include "asymov/ros2/validate_plan_service.h"
#include "coordinator_service.h"

namespace asymov::coordinator {

class Ros2Frontend {
 public:
  static StatusOr<std::unique_ptr<Ros2Frontend>> create(std::shared_ptr<transport::Participant> participant,
                                                        CoordinatorService& service,
                                                        const ros2::Ros2Options& ros2 = {});
  ~Ros2Frontend();  // cancels the ROS 2 request being planned, drops the queued ones
  Ros2Frontend(const Ros2Frontend&) = delete;
  Ros2Frontend& operator=(const Ros2Frontend&) = delete;

 private:
  Ros2Frontend(std::unique_ptr<ros2::Ros2Bridge> bridge, CoordinatorService& service);
  void run();
  void publish(const plan_service::PlanRequest& request, const plan_service::PlanResult& result);
  // Parses and publishes a request's scene (file name for diagnostics).
  void publishScene(const std::string& yaml, const std::string& name);
  // Plans one ROS 2 request (topic or action goal) through the service; progress to `progress`.
  ros2::PlanResultMsg planRequest(const ros2::PlanRequestMsg& msg, const CancelToken& cancel,
                                  const std::function<void(const ros2::PlanProgressMsg&)>& progress);

  std::unique_ptr<ros2::Ros2Bridge> bridge_;
  std::unique_ptr<ros2::ValidatePlanService> validate_;  // asymov_msgs/srv/ValidatePlan
  std::unique_ptr<ros2::PlanActionServer> action_;       // asymov_msgs/action/Plan
  CoordinatorService& service_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<ros2::PlanRequestMsg> queue_;
  bool stopping_ = false;
  CancelToken cancel_;
  std::thread thread_;
  // The ROS 2 request whose scene run() already published on arrival (publish() skips it then).
  std::mutex scene_mutex_;
  std::string scene_published_for_;
};

// The asymov request of a ROS 2 one (seed 0 -> 1, time limit <= 0 -> 60 s, default search settings).
plan_service::PlanRequest fromRos2(const ros2::PlanRequestMsg& msg);

}  // namespace asymov::coordinator
