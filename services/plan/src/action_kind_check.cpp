// An action's kind from its PDDL action's effects on `on` facts (the planner's classification).
#include <set>

#include "asymov/symbolic/on_effects.h"
#include "task_checks.h"

namespace asymov::plan::internal {

namespace {

constexpr const char* kOnPredicate = "on";

const char* fileKind(symbolic::OnEffectRole::Kind kind) {
  switch (kind) {
    case symbolic::OnEffectRole::Kind::kMotion:
      return "goto";
    case symbolic::OnEffectRole::Kind::kCompose:
      return "grasp";
    case symbolic::OnEffectRole::Kind::kDecompose:
      return "ungrasp";
    case symbolic::OnEffectRole::Kind::kSymbolic:
      return "symbolic";
    case symbolic::OnEffectRole::Kind::kUnsupported:
      break;
  }
  return "";
}

std::string whatItDoes(const symbolic::OnEffectRole& role) {
  switch (role.kind) {
    case symbolic::OnEffectRole::Kind::kMotion:
      return "moves " + role.body + " from " + role.from + " to " + role.to;
    case symbolic::OnEffectRole::Kind::kCompose:
      return role.robot + " takes " + role.object + " (becomes " + role.body + ")";
    case symbolic::OnEffectRole::Kind::kDecompose:
      return role.robot + " puts " + role.object + " down (" + role.body + " splits)";
    case symbolic::OnEffectRole::Kind::kSymbolic:
      return "changes no '" + std::string(kOnPredicate) + "' fact";
    case symbolic::OnEffectRole::Kind::kUnsupported:
      break;
  }
  return role.why_unsupported;
}

}  // namespace

void checkActionKinds(const PlanFile& plan, const symbolic::GroundTask& task,
                      const std::vector<symbolic::ActionId>& steps, const ErrorSink& error) {
  bool interface = false;
  for (const auto& f : task.facts()) interface |= f.predicate == kOnPredicate && f.args.size() == 2;
  if (!interface) return;
  const auto compositions = symbolic::declaredCompositions(task);
  const symbolic::CompositionLookup lookup = [&](const std::string& name) -> const symbolic::Composition* {
    auto it = compositions.find(name);
    return it == compositions.end() ? nullptr : &it->second;
  };
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const PlanAction& a = plan.actions[i];
    const symbolic::GroundAction& ground = task.actions()[static_cast<std::size_t>(steps[i])];
    const symbolic::OnEffectRole role = symbolic::classifyOnEffects(task, ground, kOnPredicate, lookup);
    const std::string label = actionLabel(plan, i);
    const std::string expected = fileKind(role.kind);
    if (expected.empty()) {
      error(label + ": its PDDL action has no geometric meaning (" + role.why_unsupported + ")");
      continue;
    }
    if (a.kind != expected) {
      error(label + ": kind is \"" + a.kind + "\" but its PDDL action " + whatItDoes(role) + " (kind \"" +
            expected + "\")");
      continue;
    }
    if (role.kind == symbolic::OnEffectRole::Kind::kMotion) {
      const auto c = compositions.find(role.body);
      const std::string robot = c == compositions.end() ? role.body : c->second.robot;
      const std::set<std::string> carried =
          c == compositions.end() ? std::set<std::string>{} : std::set<std::string>{c->second.object};
      if (a.motions.size() != 1) {
        error(label + ": a motion of " + role.body + " needs exactly one motion, the plan has " +
              std::to_string(a.motions.size()));
        continue;
      }
      const BodyMotion& m = a.motions.front();
      if (m.body != role.body)
        error(label + ": the motion moves body '" + m.body + "' but its PDDL action " + whatItDoes(role));
      if (m.robot != robot)
        error(label + ": the motion's robot is '" + m.robot + "' but " + role.body + " is driven by " +
              robot);
      if (std::set<std::string>(m.carried.begin(), m.carried.end()) != carried)
        error(label + ": the motion's carried objects differ from what " + role.body + " holds" +
              (carried.empty() ? std::string(" (nothing)") : " (" + *carried.begin() + ")"));
    } else if (role.kind != symbolic::OnEffectRole::Kind::kSymbolic) {
      if (a.robot != role.robot || a.object != role.object)
        error(label + ": says " + a.robot + " / " + a.object + " but its PDDL action " + whatItDoes(role));
    }
  }
}

}  // namespace asymov::plan::internal
