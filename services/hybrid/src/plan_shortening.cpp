// Plan shortening by removal of action windows, re-validated symbolically and geometrically.
#include "asymov/hybrid/plan_shortening.h"

namespace asymov::hybrid {

namespace {

// Replays `actions` (keeping the motions' end configurations from `targets`) from the initial state;
// the new steps on success.
std::optional<std::vector<SolutionStep>> replay(WorldModel& model, ActionValidator& validator,
                                                const GeometricState& initial,
                                                const std::vector<symbolic::ActionId>& actions,
                                                const std::vector<std::optional<geometry::Pose2>>& targets,
                                                const Deadline& deadline) {
  const auto& task = model.task();
  // Symbolic check first: cheap, and prunes most candidates.
  symbolic::State s = task.initialState();
  for (auto a : actions) {
    if (!task.isApplicable(s, a)) return std::nullopt;
    s = task.successor(s, a);
  }
  if (!task.isGoal(s)) return std::nullopt;
  std::vector<SolutionStep> steps;
  s = task.initialState();
  GeometricState gs = initial;
  for (std::size_t i = 0; i < actions.size(); ++i) {
    auto next = targets[i] ? validator.applyTo(s, actions[i], gs, *targets[i], deadline)
                           : validator.apply(s, actions[i], gs, {}, 1, deadline, nullptr);
    if (next.empty()) return std::nullopt;
    s = task.successor(s, actions[i]);
    gs = std::move(next.front());
    steps.push_back({actions[i], gs});
  }
  return steps;
}

}  // namespace

int shortenPlan(WorldModel& model, SearchOutcome& outcome, const Deadline& deadline, int max_window) {
  const auto meanings = classifyActions(model.task(), model.binding());
  ActionValidator validator(model, meanings);
  int removed = 0;
  bool changed = true;
  while (changed && !deadline.expired()) {
    changed = false;
    const std::size_t n = outcome.steps.size();
    for (int w = max_window; w >= 1 && !changed; --w) {
      for (std::size_t i = 0; i + static_cast<std::size_t>(w) <= n && !changed && !deadline.expired(); ++i) {
        std::vector<symbolic::ActionId> actions;
        std::vector<std::optional<geometry::Pose2>> targets;
        for (std::size_t k = 0; k < n; ++k) {
          if (k >= i && k < i + static_cast<std::size_t>(w)) continue;
          const auto& step = outcome.steps[k];
          actions.push_back(step.action);
          const ActionMeaning& m = meanings[static_cast<std::size_t>(step.action)];
          if (m.kind == ActionMeaning::Kind::kMotion) {
            targets.push_back(step.after.poses.at(m.body));
          } else {
            targets.push_back(std::nullopt);
          }
        }
        if (auto steps = replay(model, validator, outcome.initial, actions, targets, deadline)) {
          outcome.steps = std::move(*steps);
          removed += w;
          changed = true;
        }
      }
    }
  }
  return removed;
}

}  // namespace asymov::hybrid
