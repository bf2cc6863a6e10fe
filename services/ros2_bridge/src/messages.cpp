// robotPaths / solvedResult: a PlanFile as the per-robot paths and the result the bridge publishes.
#include "asymov/ros2/messages.h"

#include <algorithm>

#include "asymov/plan/plan_json.h"

namespace asymov::ros2 {

std::vector<RobotPath> robotPaths(const plan::PlanFile& plan) {
  std::vector<RobotPath> paths;
  for (const plan::BodyInfo& body : plan.bodies) {
    if (body.kind != "robot") continue;
    RobotPath path;
    path.robot = body.name;
    std::vector<plan::Waypoint> waypoints;
    for (const plan::PlanAction& action : plan.actions) {
      for (const plan::BodyMotion& motion : action.motions) {
        if (motion.robot != body.name) continue;
        waypoints.insert(waypoints.end(), motion.waypoints.begin(), motion.waypoints.end());
      }
    }
    // Motions of one robot never overlap in time; a stable sort keeps plan order on equal times.
    std::stable_sort(waypoints.begin(), waypoints.end(),
                     [](const plan::Waypoint& a, const plan::Waypoint& b) { return a.t < b.t; });
    path.poses.push_back({0.0, body.initial.x, body.initial.y, body.initial.yaw});
    for (const plan::Waypoint& w : waypoints) {
      if (w.t <= path.poses.back().t) {
        // Same instant as the previous pose (a motion starting where the last one ended).
        if (w.t == path.poses.back().t && path.poses.size() == 1) path.poses.back() = {w.t, w.x, w.y, w.yaw};
        continue;
      }
      path.poses.push_back({w.t, w.x, w.y, w.yaw});
    }
    paths.push_back(std::move(path));
  }
  return paths;
}

PlanResultMsg solvedResult(const std::string& correlation_id, const plan::PlanFile& plan) {
  PlanResultMsg result;
  result.correlation_id = correlation_id;
  result.exit_code = 0;
  result.status = "OK";
  result.plan_json = plan::planToJson(plan).dump(2);
  result.paths = robotPaths(plan);
  return result;
}

}  // namespace asymov::ros2
