// Plan shortening (aSyMov §2.3 post-processing, "extract, optimise"): removes runs of actions that the
// rest of the plan does not need — a detour, an object picked up and put back — keeping each remaining
// motion's end configuration, and keeps a removal only when the shorter plan still reaches the goal
// symbolically and every remaining action re-validates geometrically.
#pragma once

#include "asymov/hybrid/hybrid_search.h"

namespace asymov::hybrid {

// Returns the number of actions removed; `outcome.steps` is replaced by the shorter plan.
int shortenPlan(WorldModel& model, SearchOutcome& outcome, const Deadline& deadline, int max_window = 4);

}  // namespace asymov::hybrid
