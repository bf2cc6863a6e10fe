// Goal reachability before the search: can each object the goal puts into a region get there at
// all? An object only moves while carried, continuously, so its centre stays in the space where a
// disc inscribed in its footprint (at its base) is clear of the static obstacles. That space is
// over-approximated on a grid (conditional obstacles count as open, robots and movable objects as
// gone); when the goal region lies outside the object's component, no sequence of actions reaches
// the goal, and the obstacles whose removal alone would join them are named.
#pragma once

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/geometry/scene.h"
#include "asymov/hybrid/domain_binding.h"
#include "asymov/symbolic/task.h"

namespace asymov::hybrid {

// OK when every goal placement of an object in a region may be reachable (or cannot be judged:
// no box footprint around the object's origin); FAILED_PRECONDITION naming the object, the region
// and the separating obstacle(s) otherwise. Sound: never fails a goal that some plan reaches.
Status checkGoalRegionsReachable(const geometry::Scene& scene, const symbolic::GroundTask& task,
                                 const DomainBinding& binding, const Deadline& deadline);

}  // namespace asymov::hybrid
