// Team coordination (aSyMov §2.3 post-processing, "coordinate all the geometric trajectories"): the
// partial order of a sequential plan — actions sharing a body, causal links between their facts, and
// geometric interference between the volumes they sweep — and an as-soon-as-possible schedule in which
// non-interfering actions of different robots run at the same time.
#pragma once

#include <vector>

#include "asymov/hybrid/world_model.h"
#include "asymov/plan/plan_file.h"

namespace asymov::hybrid {

struct TeamSchedule {
  std::vector<std::vector<int>> predecessors;  // per action: the actions it must wait for
  double sequential_duration = 0;
  double makespan = 0;
};

// Computes the partial order of `plan` (timed sequentially) and the ASAP schedule.
TeamSchedule scheduleTeam(const WorldModel& model, const plan::PlanFile& plan);
// Re-times the actions and their waypoints of `plan` according to `schedule`.
void applySchedule(const TeamSchedule& schedule, plan::PlanFile& plan);

}  // namespace asymov::hybrid
