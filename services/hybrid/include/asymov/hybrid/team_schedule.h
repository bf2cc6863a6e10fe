// Team coordination (aSyMov §2.3 post-processing, "coordinate all the geometric trajectories"): the
// partial order of a sequential plan — actions sharing a body, causal links between their facts, and
// geometric interference between the volumes they sweep — and an as-soon-as-possible schedule in which
// non-interfering actions of different robots run at the same time. With `overlap`, two motions (or
// grasps) of different robots whose swept volumes interfere but that share no body and no fact may
// also run at once, offset in time so that their bodies never meet (checked at the poses both have at
// every sample time of either, each resting before and after its motion).
#pragma once

#include <vector>

#include "asymov/core/deadline.h"
#include "asymov/hybrid/world_model.h"
#include "asymov/plan/plan_file.h"

namespace asymov::hybrid {

struct TeamSchedule {
  std::vector<std::vector<int>> predecessors;  // per action: the actions it waits for
  std::vector<double> start;                   // per action: its start in the schedule
  double sequential_duration = 0;
  double makespan = 0;
  int overlaps = 0;  // actions started before an action they interfere with geometrically had ended
};

struct ScheduleOptions {
  bool overlap = true;  // time-offset interfering motions (else they wait for each other)
  Deadline deadline;    // once passed, the remaining actions wait (the conservative order)
};

// Computes the partial order of `plan` (timed sequentially) and the ASAP schedule.
TeamSchedule scheduleTeam(const WorldModel& model, const plan::PlanFile& plan,
                          const ScheduleOptions& options = {});
// Re-times the actions and their waypoints of `plan` according to `schedule`.
void applySchedule(const TeamSchedule& schedule, plan::PlanFile& plan);

}  // namespace asymov::hybrid
