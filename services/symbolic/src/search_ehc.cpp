// Enforced hill-climbing with helpful actions (Hoffmann & Nebel 2001, section 5.1): breadth-first
// search from the current state until a strictly better state is found.
#include <algorithm>

#include "search_internal.h"
#include "state_registry.h"

namespace asymov::symbolic::internal {

EhcOutcome runEnforcedHillClimbing(SearchContext& ctx) {
  const GroundTask& task = *ctx.task;
  FFHeuristic heuristic(ctx.task, ctx.heuristicCostType(false));
  State current = task.initialState();
  HeuristicResult current_eval = heuristic.evaluate(current, ctx.costOverride());
  ++ctx.result.evaluations;
  if (current_eval.dead_end) {
    ctx.result.status = notFound("no plan: the goal is relaxed-unreachable from the initial state");
    return EhcOutcome::kDeadEnd;
  }
  struct Node {
    std::int32_t parent;
    ActionId action;
    std::vector<ActionId> actions;  // successors to try
    State state;
  };
  std::vector<ActionId> plan, all;
  State succ;
  while (!task.isGoal(current)) {
    StateRegistry seen(current.numWords());
    seen.insert(current);
    std::vector<Node> nodes;
    nodes.push_back({-1, -1, std::move(current_eval.helpful_actions), current});
    if (!ctx.options.helpful_actions) task.applicable(current, nodes.back().actions);
    std::size_t head = 0;
    bool improved = false;
    while (head < nodes.size() && !improved) {
      if (ctx.stopRequested()) return EhcOutcome::kStopped;
      if (head >= ctx.options.ehc_plateau_limit) break;
      std::size_t index = head++;
      ++ctx.result.expansions;
      std::vector<ActionId> actions = std::move(nodes[index].actions);
      State state = std::move(nodes[index].state);
      for (ActionId a : actions) {
        if (!ctx.usable(a)) continue;
        task.successorInPlace(state, a, succ);
        ++ctx.result.generated;
        if (!seen.insert(succ).second) continue;
        HeuristicResult r = heuristic.evaluate(succ, ctx.costOverride());
        ++ctx.result.evaluations;
        if (r.dead_end) continue;
        if (r.h < current_eval.h || task.isGoal(succ)) {
          // Commit the path root -> index -> succ.
          std::vector<ActionId> path{a};
          for (auto i = static_cast<std::int32_t>(index); nodes[static_cast<std::size_t>(i)].parent >= 0;
               i = nodes[static_cast<std::size_t>(i)].parent)
            path.push_back(nodes[static_cast<std::size_t>(i)].action);
          plan.insert(plan.end(), path.rbegin(), path.rend());
          current = succ;
          current_eval = std::move(r);
          improved = true;
          break;
        }
        Node n{static_cast<std::int32_t>(index), a, {}, succ};
        if (ctx.options.helpful_actions)
          n.actions = std::move(r.helpful_actions);
        else
          task.applicable(succ, n.actions);
        nodes.push_back(std::move(n));
      }
    }
    ctx.result.states_stored = std::max(ctx.result.states_stored, seen.size());
    if (!improved) return EhcOutcome::kFailed;
  }
  ctx.result.plan = std::move(plan);
  ctx.result.status = Status::ok();
  return EhcOutcome::kSolved;
}

}  // namespace asymov::symbolic::internal
