// Hand-made plans for the plan library's tests: a robot with a box in a small room, and two robots
// crossing each other's path.
#pragma once

#include <string>

#include "asymov/plan/plan_file.h"

namespace asymov::plan::testing {

std::string dataPath(const std::string& name);

// Room 10 x 6 (outer walls, a wall along x = 5 from y = 0 to 2), robot r1 (body + forks) at (2, 3, 0),
// box fb at (6.15, 3, 0), a crate at (8, 1.5), robot r2 parked at (8.5, 4.8, pi). Plan: goto, grasp,
// goto (carrying fb), ungrasp, goto (back off); goal: fb inside [3.5, 5] x [3.8, 5.2].
// with_door: a door panel across y = 3 at x = 4 that is there until (door-open d1); the plan then
// starts with (open-door r1 d1 p_init).
PlanFile makeRoomPlan(bool with_door = false);

// Empty room 10 x 8 with r1 driving (2, 3.5, 0) -> (8, 3.5, 0) during [0, 6] and r2 driving
// (5, 6, -pi/2) -> (5, 2, -pi/2): during [6, 10] (sequential) or [0, 4] (concurrent: they meet).
PlanFile makeCrossingPlan(bool concurrent);

// r1 drives diagonally past the corner of a crate: clear at each of its waypoints (1.4 cm apart),
// in contact half-way between two of them; r2 drives 0.5 m elsewhere, concurrently (its sample
// times fall between r1's) or after r1.
PlanFile makeCornerPassPlan(bool concurrent);

// Index of the action with this pddl text, or -1.
int findAction(const PlanFile& plan, const std::string& pddl);

}  // namespace asymov::plan::testing
