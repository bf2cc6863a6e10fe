// Normalisation and grounding (FF style): quantifiers expanded over typed objects, formulas turned
// into DNF (one ground action per disjunct), parameters instantiated by a semi-naive relaxed
// reachability fixpoint over atoms (joins over reached atoms, no blind cross-products), static facts
// split off.
#pragma once

#include "asymov/core/deadline.h"
#include "asymov/core/diagnostics.h"
#include "asymov/core/status.h"
#include "asymov/symbolic/task.h"
#include "pddl_ast.h"

namespace asymov::symbolic {

// Grounding's size bounds (services/symbolic/README.md, "Limits"): beyond them grounding stops with
// RESOURCE_EXHAUSTED (exit 21) instead of exhausting the memory.
constexpr std::size_t kMaxGroundActions = 2'000'000;       // ground actions (before pruning)
constexpr std::size_t kMaxGroundAtoms = 10'000'000;        // atoms met while grounding
constexpr std::size_t kMaxParameterBindings = 20'000'000;  // action parameter tuples tried

struct GroundingLimits {
  std::size_t max_actions = kMaxGroundActions;
  std::size_t max_atoms = kMaxGroundAtoms;
  std::size_t max_bindings = kMaxParameterBindings;
};

// OK, or INVALID_ARGUMENT (with diagnostics) when the task cannot be grounded,
// DEADLINE_EXCEEDED/CANCELLED when `deadline` passed while normalising or grounding (checked at
// least every few thousand steps), RESOURCE_EXHAUSTED past a size bound above.
Status groundTask(const pddl::Domain& domain, const pddl::Problem& problem, GroundTaskData& out,
                  Diagnostics& diagnostics, const Deadline& deadline = Deadline::never(),
                  const GroundingLimits& limits = {});

}  // namespace asymov::symbolic
