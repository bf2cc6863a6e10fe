// When is each conditional obstacle there? Obstacles with `absent_when` exist only while their fact is
// false; the fact is tracked by simulating the plan's ground actions with asymov::symbolic's GroundTask.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "asymov/plan/plan_file.h"

namespace asymov::plan::internal {

class ObstaclePresence {
 public:
  // Every obstacle present all the time.
  explicit ObstaclePresence(std::size_t num_obstacles) : changes_(num_obstacles) {}
  // Is obstacle i there at time t?
  bool presentAt(std::size_t i, double t) const;
  // Obstacle i is there (or not) from time t on.
  void set(std::size_t i, double t, bool present) { changes_[i].emplace_back(t, present); }

 private:
  std::vector<std::vector<std::pair<double, bool>>> changes_;  // per obstacle, in plan order
};

// Presence of every obstacle of `plan` over time. A fact that becomes true removes the obstacle at the
// end of the action that adds it; a fact that becomes false brings it back from that action's start.
// Problems (no symbolic engine, unknown fact, an action that cannot be applied) go to `errors`; the
// affected obstacles then stay present from that point (the conservative reading).
ObstaclePresence trackObstaclePresence(const PlanFile& plan, std::vector<std::string>& errors);

// "(goto f1 a b)" -> {"goto", "f1", "a", "b"}, lower-case; empty when not "(name args...)".
std::vector<std::string> splitAtom(const std::string& text);

}  // namespace asymov::plan::internal
