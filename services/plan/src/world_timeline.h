// Where every body of a plan is at any time: robots follow their motions (resting in between),
// objects stay where they are put unless carried, then follow their carrier at the grasp transform.
#pragma once

#include <string_view>
#include <vector>

#include "asymov/geometry/pose2.h"
#include "asymov/plan/plan_file.h"

namespace asymov::plan::internal {

struct TimedMotion {
  int action = -1;
  const BodyMotion* motion = nullptr;
  double t0 = 0.0, t1 = 0.0;  // first and last waypoint time
};

// From t0 on, an object is fixed at `pose` (carrier < 0) or carried by robot body `carrier` with
// `pose` = object in robot frame.
struct ObjectSpan {
  double t0 = 0.0;
  int carrier = -1;
  geometry::Pose2 pose;
};

class WorldTimeline {
 public:
  explicit WorldTimeline(const PlanFile& plan);

  int bodyIndex(std::string_view name) const;  // -1 if unknown
  const BodyInfo& body(int i) const { return plan_->bodies[static_cast<std::size_t>(i)]; }
  bool isRobot(int i) const { return body(i).kind == "robot"; }
  std::size_t numBodies() const { return plan_->bodies.size(); }

  // Appended in time order (the validator checks that before adding).
  void addMotion(int robot, const TimedMotion& motion) {
    motions_[static_cast<std::size_t>(robot)].push_back(motion);
  }
  void addSpan(int object, const ObjectSpan& span) {
    spans_[static_cast<std::size_t>(object)].push_back(span);
  }
  const std::vector<TimedMotion>& motions(int robot) const {
    return motions_[static_cast<std::size_t>(robot)];
  }

  geometry::Pose2 poseAt(int body, double t) const;
  // Robot body carrying `object` at time t, or -1.
  int carrierAt(int object, double t) const;
  // A robot within one of its motions at time t, or an object carried by such a robot.
  bool movingAt(int body, double t) const;

 private:
  const ObjectSpan& spanAt(int object, double t) const;

  const PlanFile* plan_;
  std::vector<std::vector<TimedMotion>> motions_;  // per body (robots only)
  std::vector<std::vector<ObjectSpan>> spans_;     // per body (objects only); first span from -inf
};

// Fills `timeline` from the plan without checking anything (the validator checks): motions as given,
// grasp transforms as found at grasp time (robot pose^-1 ∘ object pose).
void replayPlan(const PlanFile& plan, WorldTimeline& timeline);

}  // namespace asymov::plan::internal
