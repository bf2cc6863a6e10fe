// Body poses over time for the validator.
#include "world_timeline.h"

#include "asymov/plan/trajectory.h"

namespace asymov::plan::internal {

WorldTimeline::WorldTimeline(const PlanFile& plan)
    : plan_(&plan), motions_(plan.bodies.size()), spans_(plan.bodies.size()) {
  for (std::size_t i = 0; i < plan.bodies.size(); ++i)
    if (plan.bodies[i].kind != "robot") spans_[i].push_back({-1e300, -1, plan.bodies[i].initial});
}

int WorldTimeline::bodyIndex(std::string_view name) const {
  for (std::size_t i = 0; i < plan_->bodies.size(); ++i)
    if (plan_->bodies[i].name == name) return static_cast<int>(i);
  return -1;
}

const ObjectSpan& WorldTimeline::spanAt(int object, double t) const {
  const auto& spans = spans_[static_cast<std::size_t>(object)];
  for (std::size_t k = spans.size(); k-- > 1;)
    if (spans[k].t0 <= t) return spans[k];
  return spans.front();
}

geometry::Pose2 WorldTimeline::poseAt(int b, double t) const {
  const auto i = static_cast<std::size_t>(b);
  if (isRobot(b)) {
    const auto& ms = motions_[i];
    for (std::size_t k = ms.size(); k-- > 0;)
      if (ms[k].t0 <= t) return plan::poseAt(ms[k].motion->waypoints, t);
    return plan_->bodies[i].initial;
  }
  const ObjectSpan& span = spanAt(b, t);
  if (span.carrier < 0) return span.pose;
  return poseAt(span.carrier, t).compose(span.pose);
}

int WorldTimeline::carrierAt(int object, double t) const {
  if (isRobot(object)) return -1;
  return spanAt(object, t).carrier;
}

bool WorldTimeline::movingAt(int b, double t) const {
  if (!isRobot(b)) {
    const int carrier = carrierAt(b, t);
    return carrier >= 0 && movingAt(carrier, t);
  }
  for (const auto& m : motions_[static_cast<std::size_t>(b)])
    if (m.t0 <= t && t <= m.t1) return true;
  return false;
}

void replayPlan(const PlanFile& plan, WorldTimeline& timeline) {
  for (const auto& a : plan.actions) {
    if (a.kind == "goto") {
      for (const auto& m : a.motions) {
        const int r = timeline.bodyIndex(m.robot);
        if (r < 0 || !timeline.isRobot(r) || m.waypoints.empty()) continue;
        timeline.addMotion(r, {a.index, &m, m.waypoints.front().t, m.waypoints.back().t});
      }
    } else if (a.kind == "grasp" || a.kind == "ungrasp") {
      const int r = timeline.bodyIndex(a.robot), o = timeline.bodyIndex(a.object);
      if (r < 0 || o < 0 || !timeline.isRobot(r) || timeline.isRobot(o)) continue;
      const geometry::Pose2 rp = timeline.poseAt(r, a.end), op = timeline.poseAt(o, a.end);
      if (a.kind == "grasp")
        timeline.addSpan(o, {a.end, r, rp.inverse().compose(op)});
      else
        timeline.addSpan(o, {a.end, -1, op});
    }
  }
}

}  // namespace asymov::plan::internal
