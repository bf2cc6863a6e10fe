// Plan shortening by removal of action windows, re-validated symbolically and geometrically.
#include "asymov/hybrid/plan_shortening.h"

#include <algorithm>

namespace asymov::hybrid {

namespace {

// End configurations of the motions of `steps` (nullopt for other actions).
std::vector<std::optional<geometry::Pose2>> motionTargets(const std::vector<SolutionStep>& steps,
                                                          const std::vector<ActionMeaning>& meanings) {
  std::vector<std::optional<geometry::Pose2>> targets;
  for (const auto& step : steps) {
    const ActionMeaning& m = meanings[static_cast<std::size_t>(step.action)];
    if (m.kind == ActionMeaning::Kind::kMotion) {
      targets.push_back(step.after.poses.at(m.body));
    } else {
      targets.push_back(std::nullopt);
    }
  }
  return targets;
}

}  // namespace

std::optional<std::vector<SolutionStep>> replayPlan(
    WorldModel& model, ActionValidator& validator, const GeometricState& initial,
    const std::vector<symbolic::ActionId>& actions,
    const std::vector<std::optional<geometry::Pose2>>& targets, const Deadline& deadline,
    const std::vector<bool>* stand_off, bool require_justified) {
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
    const bool overlap = stand_off == nullptr || !(*stand_off)[i];
    auto next = targets[i] ? validator.applyTo(s, actions[i], gs, *targets[i], deadline, overlap)
                           : validator.apply(s, actions[i], gs, {}, 1, deadline, nullptr);
    if (next.empty()) return std::nullopt;
    s = task.successor(s, actions[i]);
    gs = std::move(next.front());
    steps.push_back({actions[i], gs});
  }
  if (require_justified && !unjustifiedApproaches(steps, validator.meanings()).empty()) return std::nullopt;
  return steps;
}

std::vector<std::size_t> unjustifiedApproaches(const std::vector<SolutionStep>& steps,
                                               const std::vector<ActionMeaning>& meanings) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const ActionMeaning& m = meanings[static_cast<std::size_t>(steps[i].action)];
    if (m.kind != ActionMeaning::Kind::kMotion) continue;
    auto pending = steps[i].after.pending_grasp.find(m.body);
    if (pending == steps[i].after.pending_grasp.end()) continue;
    bool grasped = false;
    for (std::size_t j = i + 1; j < steps.size(); ++j) {  // the robot's next geometric action
      const ActionMeaning& n = meanings[static_cast<std::size_t>(steps[j].action)];
      if (n.kind == ActionMeaning::Kind::kMotion && n.body == m.body) break;
      if (n.kind == ActionMeaning::Kind::kCompose && n.robot == m.body) {
        grasped = n.object == pending->second;
        break;
      }
    }
    if (!grasped) out.push_back(i);
  }
  return out;
}

std::optional<std::vector<SolutionStep>> repairApproaches(WorldModel& model, ActionValidator& validator,
                                                          const std::vector<ActionMeaning>& meanings,
                                                          const GeometricState& initial,
                                                          const std::vector<SolutionStep>& steps,
                                                          const Deadline& deadline, int* regrasped_count) {
  if (regrasped_count != nullptr) *regrasped_count = 0;
  const std::vector<std::size_t> bad = unjustifiedApproaches(steps, meanings);
  if (bad.empty()) return steps;
  std::vector<symbolic::ActionId> actions;
  for (const auto& step : steps) actions.push_back(step.action);
  auto targets = motionTargets(steps, meanings);
  std::vector<bool> last(steps.size(), false);  // the robot's last geometric action
  std::vector<std::optional<geometry::Pose2>> stand_off_pose(steps.size());
  for (std::size_t i : bad) {
    const ActionMeaning& m = meanings[static_cast<std::size_t>(steps[i].action)];
    const auto& after = steps[i].after;
    const std::string& object = after.pending_grasp.at(m.body);
    auto object_pose = after.poses.find(object);
    if (object_pose != after.poses.end())
      stand_off_pose[i] = validator.standOff(m.body, after.poses.at(m.body), object, object_pose->second);
    last[i] = true;
    for (std::size_t j = i + 1; j < steps.size() && last[i]; ++j) {
      const ActionMeaning& n = meanings[static_cast<std::size_t>(steps[j].action)];
      if ((n.kind == ActionMeaning::Kind::kMotion && n.body == m.body) ||
          (n.kind == ActionMeaning::Kind::kCompose && n.robot == m.body))
        last[i] = false;
    }
  }
  // A robot's last approach may instead be justified at the end of the plan: the robot grasps the
  // object it slid its forks under and puts it down again where the object lay (same symbolic
  // position). Every other step keeps its configuration (B6 with eight robots: idle robots drove to
  // the approaches of delivered boxes, out of the others' way, and the stand-off pose was in it).
  symbolic::State final_state = model.task().initialState();
  for (auto a : actions) final_state = model.task().successor(final_state, a);
  std::vector<std::vector<symbolic::ActionId>> regrasp(steps.size());
  for (std::size_t i : bad) {
    if (!last[i]) continue;
    const ActionMeaning& m = meanings[static_cast<std::size_t>(steps[i].action)];
    const std::string& object = steps[i].after.pending_grasp.at(m.body);
    for (std::size_t g = 0; g < meanings.size() && regrasp[i].empty(); ++g) {
      const ActionMeaning& grasp = meanings[g];
      if (grasp.kind != ActionMeaning::Kind::kCompose || grasp.robot != m.body || grasp.object != object ||
          grasp.from != m.to || !model.task().isApplicable(final_state, static_cast<symbolic::ActionId>(g)))
        continue;
      for (std::size_t u = 0; u < meanings.size() && regrasp[i].empty(); ++u) {
        const ActionMeaning& put = meanings[u];
        if (put.kind != ActionMeaning::Kind::kDecompose || put.body != grasp.body || put.object != object ||
            put.object_position != grasp.object_position)
          continue;
        for (std::size_t v = 0; v < meanings.size(); ++v) {
          const ActionMeaning& carry = meanings[v];
          if (carry.kind == ActionMeaning::Kind::kMotion && carry.body == grasp.body &&
              carry.from == grasp.to && carry.to == put.from) {
            regrasp[i] = {static_cast<symbolic::ActionId>(g), static_cast<symbolic::ActionId>(v),
                          static_cast<symbolic::ActionId>(u)};
            break;
          }
        }
      }
    }
  }
  std::vector<bool> regrasped(steps.size(), false);  // approaches justified at the end of the plan
  // One attempt: the approaches of `stand` end at their stand-off pose, those of `drop` are left out,
  // those of `regrasped` are followed by their object's re-placement at the end.
  auto attempt = [&](const std::vector<bool>& stand, const std::vector<bool>& drop, bool require_justified) {
    std::vector<symbolic::ActionId> kept_actions;
    std::vector<std::optional<geometry::Pose2>> kept_targets;
    std::vector<bool> kept_stand_off;
    for (std::size_t i = 0; i < steps.size(); ++i) {
      if (drop[i]) continue;
      kept_actions.push_back(actions[i]);
      kept_targets.push_back(stand[i] ? stand_off_pose[i] : targets[i]);
      kept_stand_off.push_back(stand[i]);
    }
    for (std::size_t i = 0; i < steps.size(); ++i) {
      if (!regrasped[i]) continue;
      for (auto a : regrasp[i]) {
        kept_actions.push_back(a);
        kept_targets.push_back(std::nullopt);
        kept_stand_off.push_back(false);
      }
    }
    return replayPlan(model, validator, initial, kept_actions, kept_targets, deadline, &kept_stand_off,
                      require_justified);
  };
  const std::vector<bool> none(steps.size(), false);
  const bool every_stand_off =
      std::all_of(bad.begin(), bad.end(), [&](std::size_t i) { return stand_off_pose[i].has_value(); });
  if (every_stand_off) {
    std::vector<bool> stand_off(steps.size(), false);
    for (std::size_t i : bad) stand_off[i] = true;
    if (auto repaired = attempt(stand_off, none, true)) return repaired;
    // Stand-off poses got in the way: drop the approaches nothing follows, stand the others off.
    if (std::any_of(last.begin(), last.end(), [](bool b) { return b; })) {
      std::vector<bool> others = stand_off;
      for (std::size_t i = 0; i < steps.size(); ++i) others[i] = others[i] && !last[i];
      if (auto repaired = attempt(others, last, true)) return repaired;
    }
  }
  // One approach at a time, keeping each repair that still replays: a stand-off that blocks another
  // robot's later motion spoils only its own repair (B6 with eight robots).
  std::vector<bool> stand(steps.size(), false), drop(steps.size(), false);
  std::optional<std::vector<SolutionStep>> replayed;  // the replay with every repair kept so far
  for (std::size_t i : bad) {
    if (deadline.expired()) return std::nullopt;
    std::optional<std::vector<SolutionStep>> fixed;
    if (stand_off_pose[i]) {
      stand[i] = true;
      fixed = attempt(stand, drop, false);
      if (!fixed) stand[i] = false;
    }
    if (!fixed && !regrasp[i].empty()) {
      regrasped[i] = true;
      fixed = attempt(stand, drop, false);
      if (!fixed) regrasped[i] = false;
    }
    if (!fixed && last[i]) {
      drop[i] = true;
      fixed = attempt(stand, drop, false);
      if (!fixed) drop[i] = false;
    }
    if (!fixed) return std::nullopt;
    replayed = std::move(fixed);
  }
  // The last replay holds every repair: accepted when no approach is left unjustified.
  if (!replayed || !unjustifiedApproaches(*replayed, meanings).empty()) return std::nullopt;
  if (regrasped_count != nullptr)
    *regrasped_count = static_cast<int>(std::count(regrasped.begin(), regrasped.end(), true));
  return replayed;
}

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
        std::vector<SolutionStep> kept;
        for (std::size_t k = 0; k < n; ++k) {
          if (k < i || k >= i + static_cast<std::size_t>(w)) kept.push_back(outcome.steps[k]);
        }
        std::vector<symbolic::ActionId> actions;
        for (const auto& step : kept) actions.push_back(step.action);
        if (auto steps = replayPlan(model, validator, outcome.initial, actions, motionTargets(kept, meanings),
                                    deadline)) {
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
