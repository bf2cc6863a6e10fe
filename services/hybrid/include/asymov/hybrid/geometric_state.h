// GeometricState: one valid combination of configurations, one per geometric position of a hybrid
// state (aSyMov §3 "geometric state"). A hybrid state keeps a LIST of them; back-propagation adds more.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "asymov/geometry/collision_world.h"
#include "asymov/roadmap/roadmap.h"

namespace asymov::hybrid {

// The path a motion took, with the bodies it was validated against (kept for post-processing).
struct MotionRecord {
  std::string body;
  roadmap::Path path;
  std::vector<geometry::PlacedBody> others;
  std::vector<geometry::BodyId> allow_overlap;
};

struct GeometricState {
  // Configuration of every symbolic body that is currently `on` a position (robots alone, composed
  // robots, objects not carried).
  std::map<std::string, geometry::Pose2> poses;
  // Composed robots holding their object from the other end (grasp yaw + pi).
  std::map<std::string, bool> reversed;
  // Robots whose overlap parts (forks) are under an object they went to grasp (robot -> object).
  // The forks may slide under it only right before the grasp (the plan validator's rule,
  // docs/plan-format.md "Fork overlaps"): an approach that no grasp follows is repaired before the
  // plan is accepted (plan_shortening.h, repairApproaches).
  std::map<std::string, std::string> pending_grasp;
  // Where a composed robot's object is, given the composed robot's configuration.
  geometry::Pose2 heldObjectPose(const std::string& composed, const geometry::Pose2& robot_pose,
                                 const geometry::Pose2& grasp) const;
  // Index of the geometric state of the parent hybrid state this one was derived from (-1 at root).
  int parent = -1;
  // The motion of the action that produced it (goto only): a general_motion link between the
  // accessibility-list elements of the two geometric positions. Grasp/ungrasp are roadmap_switch
  // links (same configuration, other roadmap) and carry no motion.
  std::shared_ptr<const MotionRecord> motion;
  // Fingerprint of the configurations (for recording impossible combinations).
  std::uint64_t signature() const;
};

}  // namespace asymov::hybrid
