// Plan shortening (aSyMov §2.3 post-processing, "extract, optimise"): removes runs of actions that the
// rest of the plan does not need — a detour, an object picked up and put back — keeping each remaining
// motion's end configuration, and keeps a removal only when the shorter plan still reaches the goal
// symbolically and every remaining action re-validates geometrically.
#pragma once

#include <optional>
#include <vector>

#include "asymov/hybrid/hybrid_search.h"

namespace asymov::hybrid {

// Shortening (after the search, before extraction): removes runs of up to `max_window` actions of
// the plan or of one robot (picked up and put back, a detour), merges a motion with the same body's
// next motion, and re-links the symbolic plan where a removal broke a body's chain of positions
// (PlanRelinker); each change is kept when the re-linked plan reaches the goal, every action after
// the change re-validates geometrically (each motion to the end configuration it had) and no more
// robots hold an object at the end. Returns the number of actions removed; `outcome.steps` is
// replaced by the shorter plan. Deterministic: bounded by a count of replays, not only by `deadline`.
int shortenPlan(WorldModel& model, SearchOutcome& outcome, const Deadline& deadline, int max_window = 4);

// Robots still holding an object at the end of the plan (and that the goal does not name) put it
// down: a put-down where they stand, else a motion to a put-down position and the put-down, each
// validated geometrically (the lazy choice) and keeping the goal. Returns the robots freed.
int freeRobotsAtEnd(WorldModel& model, SearchOutcome& outcome, const Deadline& deadline);

// Replays `actions` from `initial` (each motion to its end configuration in `targets` when set, else
// the validator's lazy choice). The new steps when every action validates, the goal holds and every
// approach that slides forks under an object is followed by the grasp of that object
// (approachesJustified; skipped when !require_justified). `stand_off`: motions that may not slide
// under the object they approach.
std::optional<std::vector<SolutionStep>> replayPlan(
    WorldModel& model, ActionValidator& validator, const GeometricState& initial,
    const std::vector<symbolic::ActionId>& actions,
    const std::vector<std::optional<geometry::Pose2>>& targets, const Deadline& deadline,
    const std::vector<bool>* stand_off = nullptr, bool require_justified = true);

// Indices of the motions that end with the robot's forks under an object (pending_grasp) and are not
// followed by that robot's grasp — approaches the plan validator would reject.
std::vector<std::size_t> unjustifiedApproaches(const std::vector<SolutionStep>& steps,
                                               const std::vector<ActionMeaning>& meanings);

// Repairs the unjustified approaches of a goal plan: each ends at a stand-off pose instead (forks
// out, ActionValidator::standOff), or, when that does not replay, the approaches that are their
// robot's last geometric action are dropped; when neither replays for all at once, they are repaired
// one at a time (a stand-off that gets in the way of another robot's later motion spoils only its
// own repair), each by its stand-off pose, else — for a robot's last approach — by a re-placement
// at the end of the plan (the robot grasps the object and puts it down again at the same symbolic
// position; `regrasped` counts them), else by dropping it. The other motions keep their end
// configurations and everything is re-validated. Returns `steps` unchanged when nothing needs
// repair; nullopt when no repair replays (the search then goes on).
std::optional<std::vector<SolutionStep>> repairApproaches(WorldModel& model, ActionValidator& validator,
                                                          const std::vector<ActionMeaning>& meanings,
                                                          const GeometricState& initial,
                                                          const std::vector<SolutionStep>& steps,
                                                          const Deadline& deadline, int* regrasped = nullptr);

}  // namespace asymov::hybrid
