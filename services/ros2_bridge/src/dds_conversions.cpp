// Plain structs <-> generated ROS 2 DDS types.
#include "internal/dds_conversions.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "asymov/ros2/topics.h"

namespace asymov::ros2::internal {

builtin_interfaces::msg::Time toRosTime(double seconds) {
  builtin_interfaces::msg::Time time;
  if (!(seconds > 0.0)) return time;  // also NaN
  double whole = std::floor(seconds);
  auto nanos = static_cast<std::int64_t>(std::llround((seconds - whole) * 1e9));
  auto sec = static_cast<std::int64_t>(whole);
  if (nanos >= 1000000000) {
    sec += 1;
    nanos -= 1000000000;
  }
  time.sec(static_cast<std::int32_t>(std::min<std::int64_t>(sec, 0x7fffffff)));
  time.nanosec(static_cast<std::uint32_t>(nanos));
  return time;
}

double fromRosTime(const builtin_interfaces::msg::Time& time) {
  return static_cast<double>(time.sec()) + static_cast<double>(time.nanosec()) * 1e-9;
}

geometry_msgs::msg::Pose toRosPose(double x, double y, double z, double yaw) {
  geometry_msgs::msg::Pose pose;
  pose.position().x(x);
  pose.position().y(y);
  pose.position().z(z);
  pose.orientation().x(0.0);
  pose.orientation().y(0.0);
  pose.orientation().z(std::sin(yaw / 2.0));
  pose.orientation().w(std::cos(yaw / 2.0));
  return pose;
}

double yawOf(const geometry_msgs::msg::Quaternion& q) {
  return std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
}

builtin_interfaces::msg::Time rosTimeOfNanoseconds(std::int64_t ns) {
  builtin_interfaces::msg::Time time;
  if (ns <= 0) return time;
  time.sec(static_cast<std::int32_t>(ns / 1'000'000'000));
  time.nanosec(static_cast<std::uint32_t>(ns % 1'000'000'000));
  return time;
}

std::int64_t nanosecondsOf(const builtin_interfaces::msg::Time& time) {
  return static_cast<std::int64_t>(time.sec()) * 1'000'000'000 + static_cast<std::int64_t>(time.nanosec());
}

std::int64_t wallClockNanoseconds() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

nav_msgs::msg::Path toDds(const RobotPath& path, const Stamping& stamping) {
  nav_msgs::msg::Path out;
  out.header().frame_id(stamping.frame_id);
  out.header().stamp(rosTimeOfNanoseconds(stamping.origin_ns));
  out.poses().reserve(path.poses.size());
  for (const TimedPose& p : path.poses) {
    geometry_msgs::msg::PoseStamped stamped;
    stamped.header().frame_id(stamping.frame_id);
    const double t = p.t > 0.0 ? p.t : 0.0;  // also NaN
    stamped.header().stamp(rosTimeOfNanoseconds(stamping.origin_ns + std::llround(t * 1e9)));
    stamped.pose(toRosPose(p.x, p.y, 0.0, p.yaw));
    out.poses().push_back(std::move(stamped));
  }
  return out;
}

RobotPath fromDds(const std::string& robot, const nav_msgs::msg::Path& path) {
  RobotPath out;
  out.robot = robot;
  const std::int64_t origin = nanosecondsOf(path.header().stamp());
  for (const auto& stamped : path.poses()) {
    out.poses.push_back({static_cast<double>(nanosecondsOf(stamped.header().stamp()) - origin) * 1e-9,
                         stamped.pose().position().x(), stamped.pose().position().y(),
                         yawOf(stamped.pose().orientation())});
  }
  return out;
}

namespace {

// asymov_msgs/PlanRequest and the Plan action's goal share their problem fields.
template <typename Dds>
void copyProblem(const Dds& in, PlanRequestMsg& out) {
  out.scene_yaml = in.scene_yaml();
  out.scene_file_name = in.scene_file_name();
  out.domain_pddl = in.domain_pddl();
  out.domain_file_name = in.domain_file_name();
  out.problem_pddl = in.problem_pddl();
  out.problem_file_name = in.problem_file_name();
  out.seed = in.seed();
  out.time_limit = in.time_limit();
}

// asymov_msgs/PlanResult and the Plan action's result share their fields (but correlation_id).
template <typename Dds>
void copyResult(const PlanResultMsg& in, const Stamping& stamping, Dds& out) {
  out.exit_code(in.exit_code);
  out.status(in.status);
  out.diagnostics(in.diagnostics);
  out.plan_json(in.plan_json);
  for (const RobotPath& path : in.paths) {
    out.robot_names().push_back(path.robot);
    out.paths().push_back(toDds(path, stamping));
  }
}

}  // namespace

asymov_msgs::msg::PlanResult toDds(const PlanResultMsg& result, const Stamping& stamping) {
  asymov_msgs::msg::PlanResult out;
  out.correlation_id(result.correlation_id);
  copyResult(result, stamping, out);
  return out;
}

PlanResultMsg fromDds(const asymov_msgs::msg::PlanResult& result) {
  PlanResultMsg out;
  out.correlation_id = result.correlation_id();
  out.exit_code = result.exit_code();
  out.status = result.status();
  out.diagnostics = result.diagnostics();
  out.plan_json = result.plan_json();
  for (std::size_t i = 0; i < result.paths().size(); ++i) {
    std::string robot = i < result.robot_names().size() ? result.robot_names()[i] : std::string();
    out.paths.push_back(fromDds(robot, result.paths()[i]));
  }
  return out;
}

asymov_msgs::msg::PlanProgress toDds(const PlanProgressMsg& progress) {
  asymov_msgs::msg::PlanProgress out;
  out.correlation_id(progress.correlation_id);
  out.seconds(progress.seconds);
  out.expansions(progress.expansions);
  out.roadmap_nodes(progress.roadmap_nodes);
  out.text(progress.text);
  return out;
}

PlanProgressMsg fromDds(const asymov_msgs::msg::PlanProgress& progress) {
  return {progress.correlation_id(), progress.seconds(), progress.expansions(), progress.roadmap_nodes(),
          progress.text()};
}

asymov_msgs::msg::PlanRequest toDds(const PlanRequestMsg& request) {
  asymov_msgs::msg::PlanRequest out;
  out.correlation_id(request.correlation_id);
  out.scene_yaml(request.scene_yaml);
  out.scene_file_name(request.scene_file_name);
  out.domain_pddl(request.domain_pddl);
  out.domain_file_name(request.domain_file_name);
  out.problem_pddl(request.problem_pddl);
  out.problem_file_name(request.problem_file_name);
  out.seed(request.seed);
  out.time_limit(request.time_limit);
  return out;
}

PlanRequestMsg fromDds(const asymov_msgs::msg::PlanRequest& request) {
  PlanRequestMsg out;
  out.correlation_id = request.correlation_id();
  copyProblem(request, out);
  return out;
}

PlanRequestMsg fromDds(const asymov_msgs::action::Plan_Goal& goal, const std::string& correlation_id) {
  PlanRequestMsg out;
  out.correlation_id = correlation_id;
  copyProblem(goal, out);
  return out;
}

asymov_msgs::action::Plan_Result toActionResult(const PlanResultMsg& result, const Stamping& stamping) {
  asymov_msgs::action::Plan_Result out;
  copyResult(result, stamping, out);
  return out;
}

}  // namespace asymov::ros2::internal
