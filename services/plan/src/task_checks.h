// Checks of a plan against its ground task (asymov::symbolic): each action's kind from its PDDL
// action's effects on `on` facts (asymov::symbolic::classifyOnEffects, as the planner classifies
// them), the places of symbolic actions from the specific positions of their parameters, and the
// causal order of the action intervals. Only with asymov::symbolic (ASYMOV_PLAN_HAVE_SYMBOLIC).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "asymov/plan/plan_file.h"
#include "asymov/symbolic/task.h"

namespace asymov::plan::internal {

using ErrorSink = std::function<void(const std::string&)>;

// The plan's actions as ground actions of `task`, in plan order; stops (shorter than plan.actions) at
// the first unknown or inapplicable step, which the symbolic validator reports.
std::vector<symbolic::ActionId> groundPlanSteps(const PlanFile& plan, const symbolic::GroundTask& task);

// "action 3 (goto f1 a b)".
std::string actionLabel(const PlanFile& plan, std::size_t action);

// Kind (goto/grasp/ungrasp/symbolic) and its robot, object, moving body and carried objects, derived
// from how the PDDL action changes `on` facts. Skipped for domains without `on` facts (no aSyMov
// geometric interface).
void checkActionKinds(const PlanFile& plan, const symbolic::GroundTask& task,
                      const std::vector<symbolic::ActionId>& steps, const ErrorSink& error);

// A symbolic action names as places exactly the parameters that are a robot's specific positions in a
// region (is-specific-pos P REGION, belongs-to P ROBOT T), each with that region, and that robot.
void checkSymbolicPlaceNames(const PlanFile& plan, const symbolic::GroundTask& task,
                             const std::vector<symbolic::ActionId>& steps, const ErrorSink& error);

// An action starts no earlier than the end of the actions that made its preconditions true (the
// latest such action before it in plan order) and overlaps no action that makes one of them false.
void checkCausalOrder(const PlanFile& plan, const symbolic::GroundTask& task,
                      const std::vector<symbolic::ActionId>& steps, double time_tolerance,
                      const ErrorSink& error);

}  // namespace asymov::plan::internal
