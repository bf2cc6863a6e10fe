// Robot portfolio: the team search and, when it is slow, each robot acting alone, taking turns on
// one WorldModel. With several robots the search interleaves their choices, and a problem that one
// robot could solve alone (clear a row of crates, then carry the payloads through) can drown in the
// combinations: a 3 x 2 crate wall with 2 robots was unsolved in 60 s, with 1 robot solved in 0.4 s.
// The team search runs first (most problems end there, with the same plan as without the portfolio);
// past PortfolioSettings::team_first_expansions (or _validations), or when it failed geometrically
// with time left, a search per robot (the others stay where they are, SearchSettings::only_robots)
// joins it, and they take turns: each robot alone a slice of validations, then the team as many as
// they used together, the slices doubling every round. Turns are counted in validations (the
// geometric work; a search whose candidates keep failing validates without expanding), never in
// seconds, so the plan does not depend on the machine's speed. The roadmaps grown by one search
// serve the others.
#pragma once

#include <cstdint>
#include <string>

#include "asymov/core/deadline.h"
#include "asymov/hybrid/hybrid_search.h"
#include "asymov/hybrid/world_model.h"

namespace asymov::hybrid {

struct PortfolioSettings {
  bool enabled = true;
  std::uint64_t team_first_expansions = 300;    // the team search alone, before any turn, up to this
  std::uint64_t team_first_validations = 4000;  // ... or this many validations
  std::uint64_t first_slice = 500;              // validations of each robot alone in the first round
  std::uint64_t max_slice = 32000;              // the slices double every round up to this
};

struct PortfolioOutcome {
  SearchOutcome outcome;  // the winner's (its statistics count every search's work)
  std::string how;        // "team", or which search found the plan and after what
};

PortfolioOutcome searchWithRobotPortfolio(WorldModel& model, const SearchSettings& settings,
                                          const PortfolioSettings& portfolio, const Deadline& deadline,
                                          const ProgressFn& progress = {});

}  // namespace asymov::hybrid
