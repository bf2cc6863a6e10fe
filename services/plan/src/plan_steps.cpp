// The plan's actions as ground actions of its task.
#include "fact_timeline.h"
#include "task_checks.h"

namespace asymov::plan::internal {

std::vector<symbolic::ActionId> groundPlanSteps(const PlanFile& plan, const symbolic::GroundTask& task) {
  std::vector<symbolic::ActionId> steps;
  symbolic::State state = task.initialState();
  for (const auto& action : plan.actions) {
    const auto atom = splitAtom(action.pddl);
    if (atom.empty()) break;
    const auto id = task.findAction(atom[0], std::vector<std::string>(atom.begin() + 1, atom.end()));
    if (!id || !task.isApplicable(state, *id)) break;
    state = task.successor(state, *id);
    steps.push_back(*id);
  }
  return steps;
}

std::string actionLabel(const PlanFile& plan, std::size_t action) {
  const auto& a = plan.actions[action];
  return "action " + std::to_string(action) + " " + (a.pddl.empty() ? "(" + a.kind + ")" : a.pddl);
}

}  // namespace asymov::plan::internal
