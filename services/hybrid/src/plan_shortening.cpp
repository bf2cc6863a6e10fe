// Plan shortening by removal of action windows, re-validated symbolically and geometrically.
#include "asymov/hybrid/plan_shortening.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "asymov/hybrid/plan_relinking.h"

namespace asymov::hybrid {

namespace {

// Geometric replays one shortening may spend (a bound that does not depend on the clock, so the same
// search gives the same plan).
constexpr int kMaxShorteningReplays = 400;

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

// The geometric replay of `actions` from (sym, gs): each motion to its end configuration in
// `targets` when set, else the validator's lazy choice. nullopt when an action does not validate.
std::optional<std::vector<SolutionStep>> replayTail(
    const symbolic::GroundTask& task, ActionValidator& validator, symbolic::State s, GeometricState gs,
    const std::vector<symbolic::ActionId>& actions,
    const std::vector<std::optional<geometry::Pose2>>& targets, const Deadline& deadline) {
  std::vector<SolutionStep> steps;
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

// Who acts in an action: the robot that moves, grasps or puts down ("" for a symbolic action).
std::string agentOf(const ActionMeaning& m, const DomainBinding& binding) {
  switch (m.kind) {
    case ActionMeaning::Kind::kMotion: {
      const SymbolicBody* b = binding.body(m.body);
      return b == nullptr ? m.body : b->robot;
    }
    case ActionMeaning::Kind::kCompose:
    case ActionMeaning::Kind::kDecompose:
      return m.robot;
    default:
      return {};
  }
}

// A shortening to try: the steps `removed` (sorted) are left out; when `merged_into` is set, that
// step's motion is replaced by `merged` (the same body's motion on to where its next motion went,
// the step removed), ending at the next motion's end configuration.
struct Shortening {
  std::vector<std::size_t> removed;
  std::optional<std::size_t> merged_into;
  symbolic::ActionId merged = 0;
};

// The shortenings tried, most actions removed first: runs of up to `max_window` consecutive actions
// of the plan, and of one robot's own actions (an object picked up and put back while other robots
// act in between; a motion and the same robot's next one); and each motion merged with the next
// motion of the same body (one motion from where the first started to where the second ended).
std::vector<Shortening> shorteningCandidates(const symbolic::GroundTask& task,
                                             const std::vector<SolutionStep>& steps,
                                             const std::vector<ActionMeaning>& meanings,
                                             const DomainBinding& binding, int max_window) {
  std::set<std::vector<std::size_t>> unique;
  const std::size_t n = steps.size();
  const auto w_max = static_cast<std::size_t>(std::max(max_window, 1));
  for (std::size_t w = 1; w <= w_max; ++w) {
    for (std::size_t i = 0; i + w <= n; ++i) {
      std::vector<std::size_t> window(w);
      for (std::size_t k = 0; k < w; ++k) window[k] = i + k;
      unique.insert(std::move(window));
    }
  }
  std::map<std::string, std::vector<std::size_t>> by_agent;
  for (std::size_t i = 0; i < n; ++i) {
    std::string agent = agentOf(meanings[static_cast<std::size_t>(steps[i].action)], binding);
    if (!agent.empty()) by_agent[agent].push_back(i);
  }
  std::vector<Shortening> merges;
  for (const auto& [agent, own] : by_agent) {
    for (std::size_t w = 2; w <= w_max; ++w) {
      for (std::size_t i = 0; i + w <= own.size(); ++i)
        unique.insert(std::vector<std::size_t>(own.begin() + static_cast<std::ptrdiff_t>(i),
                                               own.begin() + static_cast<std::ptrdiff_t>(i + w)));
    }
    for (std::size_t k = 0; k + 1 < own.size(); ++k) {
      const ActionMeaning& first = meanings[static_cast<std::size_t>(steps[own[k]].action)];
      const ActionMeaning& second = meanings[static_cast<std::size_t>(steps[own[k + 1]].action)];
      if (first.kind != ActionMeaning::Kind::kMotion || second.kind != ActionMeaning::Kind::kMotion ||
          first.body != second.body || first.to != second.from || first.from == second.to)
        continue;
      const symbolic::GroundAction& ga = task.actions()[static_cast<std::size_t>(steps[own[k]].action)];
      std::vector<std::string> args = ga.args;
      std::replace(args.begin(), args.end(), first.to, second.to);
      if (auto merged = task.findAction(ga.name, args)) merges.push_back({{own[k + 1]}, own[k], *merged});
    }
  }
  std::vector<Shortening> out;
  for (const auto& removed : unique) out.push_back({removed, std::nullopt, 0});
  out.insert(out.end(), merges.begin(), merges.end());
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.removed.size() > b.removed.size(); });
  return out;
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

int freeRobotsAtEnd(WorldModel& model, SearchOutcome& outcome, const Deadline& deadline) {
  const auto& task = model.task();
  const auto& binding = model.binding();
  const auto meanings = classifyActions(task, binding);
  ActionValidator validator(model, meanings);
  symbolic::State s = task.initialState();
  for (const auto& step : outcome.steps) s = task.successor(s, step.action);
  std::set<std::string> in_goal;  // bodies the goal names: left as the goal wants them
  for (auto f : task.goalFacts()) {
    for (const auto& a : task.facts()[static_cast<std::size_t>(f)].args) in_goal.insert(a);
  }
  int freed = 0;
  for (const auto& [name, body] : binding.bodies()) {
    if (body.kind != SymbolicBody::Kind::kComposed || in_goal.count(name) || deadline.expired()) continue;
    // Put-downs of `name` from where it is: a put-down alone, else a motion to a put-down position
    // first (action-id order, so the same plan gives the same put-down).
    std::vector<std::vector<symbolic::ActionId>> options;
    for (std::size_t u = 0; u < meanings.size(); ++u) {
      if (meanings[u].kind == ActionMeaning::Kind::kDecompose && meanings[u].body == name &&
          task.isApplicable(s, static_cast<symbolic::ActionId>(u)))
        options.push_back({static_cast<symbolic::ActionId>(u)});
    }
    if (options.empty()) {
      for (std::size_t v = 0; v < meanings.size(); ++v) {
        if (meanings[v].kind != ActionMeaning::Kind::kMotion || meanings[v].body != name ||
            !task.isApplicable(s, static_cast<symbolic::ActionId>(v)))
          continue;
        const symbolic::State after = task.successor(s, static_cast<symbolic::ActionId>(v));
        for (std::size_t u = 0; u < meanings.size(); ++u) {
          if (meanings[u].kind == ActionMeaning::Kind::kDecompose && meanings[u].body == name &&
              task.isApplicable(after, static_cast<symbolic::ActionId>(u)))
            options.push_back({static_cast<symbolic::ActionId>(v), static_cast<symbolic::ActionId>(u)});
        }
      }
    }
    for (const auto& option : options) {
      symbolic::State end = s;
      for (auto a : option) end = task.successor(end, a);
      if (!task.isGoal(end)) continue;
      const GeometricState& gs = outcome.steps.empty() ? outcome.initial : outcome.steps.back().after;
      auto replayed = replayTail(task, validator, s, gs, option,
                                 std::vector<std::optional<geometry::Pose2>>(option.size()), deadline);
      if (!replayed) continue;
      for (auto& step : *replayed) outcome.steps.push_back(std::move(step));
      s = std::move(end);
      ++freed;
      break;
    }
  }
  return freed;
}

int shortenPlan(WorldModel& model, SearchOutcome& outcome, const Deadline& deadline, int max_window) {
  const auto meanings = classifyActions(model.task(), model.binding());
  ActionValidator validator(model, meanings);
  const PlanRelinker relinker(model.task(), model.binding(), meanings);
  const auto& task = model.task();
  const std::size_t found = outcome.steps.size();
  int replays = 0;
  int holding_at_end = 0;
  {
    symbolic::State s = task.initialState();
    for (const auto& step : outcome.steps) s = task.successor(s, step.action);
    holding_at_end = relinker.holding(s);
  }
  bool changed = true;
  while (changed && !deadline.expired() && replays < kMaxShorteningReplays) {
    changed = false;
    const std::vector<SolutionStep>& steps = outcome.steps;
    for (const Shortening& c : shorteningCandidates(task, steps, meanings, model.binding(), max_window)) {
      if (deadline.expired() || replays >= kMaxShorteningReplays) break;
      std::vector<symbolic::ActionId> kept;
      std::vector<std::size_t> kept_index;  // the step each kept action stands for (its end configuration)
      for (std::size_t k = 0, r = 0; k < steps.size(); ++k) {
        if (r < c.removed.size() && c.removed[r] == k) {
          ++r;
          continue;
        }
        const bool merged = c.merged_into == k;
        kept.push_back(merged ? c.merged : steps[k].action);
        kept_index.push_back(merged ? c.removed.front() : k);
      }
      // Symbolic check first (cheap, prunes most candidates): the plan re-linked where the removal
      // broke a body's chain of positions (a motion after a removed one starts where the body is).
      auto relinked = relinker.relink(kept);
      // A shorter plan may not leave more robots holding an object at the end (a final put-down
      // the goal does not need is still kept: the robot is free for what comes next).
      if (!relinked || relinked->holding > holding_at_end) continue;
      // The actions before the first changed one are unchanged: their steps are kept as they are.
      const std::size_t prefix = std::min(c.removed.front(), c.merged_into.value_or(c.removed.front()));
      std::vector<symbolic::ActionId> tail;
      std::vector<std::optional<geometry::Pose2>> targets;
      for (std::size_t j = prefix; j < relinked->actions.size(); ++j) {
        const symbolic::ActionId a = relinked->actions[j];
        const SolutionStep& was = steps[kept_index[relinked->origin[j]]];
        const ActionMeaning& m = meanings[static_cast<std::size_t>(a)];
        tail.push_back(a);
        // Each remaining motion keeps the end configuration it had.
        if (m.kind == ActionMeaning::Kind::kMotion && was.after.poses.count(m.body)) {
          targets.push_back(was.after.poses.at(m.body));
        } else {
          targets.push_back(std::nullopt);
        }
      }
      ++replays;
      symbolic::State s = task.initialState();
      for (std::size_t k = 0; k < prefix; ++k) s = task.successor(s, steps[k].action);
      const GeometricState& from = prefix == 0 ? outcome.initial : steps[prefix - 1].after;
      auto replayed = replayTail(task, validator, s, from, tail, targets, deadline);
      if (!replayed) continue;
      std::vector<SolutionStep> shorter(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(prefix));
      for (auto& step : *replayed) shorter.push_back(std::move(step));
      if (!unjustifiedApproaches(shorter, meanings).empty()) {
        // The removal left a robot with its forks under an object it no longer grasps (it had taken
        // the object only to get out of another robot's way): its approach ends at a stand-off pose
        // instead, when that still replays and the plan is still shorter (no re-placement at the end).
        int regrasped = 0;
        auto repaired =
            repairApproaches(model, validator, meanings, outcome.initial, shorter, deadline, &regrasped);
        ++replays;
        if (!repaired || regrasped != 0 || repaired->size() >= steps.size()) continue;
        shorter = std::move(*repaired);
      }
      outcome.steps = std::move(shorter);
      changed = true;
      break;
    }
  }
  return static_cast<int>(found) - static_cast<int>(outcome.steps.size());
}

}  // namespace asymov::hybrid
