// Normalisation and grounding (FF style): quantifiers expanded over typed objects, formulas turned
// into DNF (one ground action per disjunct), parameters instantiated by a semi-naive relaxed
// reachability fixpoint over atoms (joins over reached atoms, no blind cross-products), static facts
// split off.
#pragma once

#include "asymov/core/diagnostics.h"
#include "asymov/symbolic/task.h"
#include "pddl_ast.h"

namespace asymov::symbolic {

// Returns false (with diagnostics) when the task cannot be grounded.
bool groundTask(const pddl::Domain& domain, const pddl::Problem& problem, GroundTaskData& out,
                Diagnostics& diagnostics);

}  // namespace asymov::symbolic
