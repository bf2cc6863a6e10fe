// Classification of ground actions by their effects on `on` facts: asymov::symbolic::classifyOnEffects
// (shared with the independent plan validator) with the compositions of the domain binding.
#include "asymov/hybrid/action_meaning.h"

#include <map>

#include "asymov/symbolic/on_effects.h"

namespace asymov::hybrid {

std::string_view actionKindName(ActionMeaning::Kind kind) {
  switch (kind) {
    case ActionMeaning::Kind::kMotion:
      return "motion";
    case ActionMeaning::Kind::kCompose:
      return "compose";
    case ActionMeaning::Kind::kDecompose:
      return "decompose";
    case ActionMeaning::Kind::kSymbolic:
      return "symbolic";
    case ActionMeaning::Kind::kUnsupported:
      return "unsupported";
  }
  return "?";
}

namespace {

ActionMeaning::Kind kindOf(symbolic::OnEffectRole::Kind kind) {
  switch (kind) {
    case symbolic::OnEffectRole::Kind::kMotion:
      return ActionMeaning::Kind::kMotion;
    case symbolic::OnEffectRole::Kind::kCompose:
      return ActionMeaning::Kind::kCompose;
    case symbolic::OnEffectRole::Kind::kDecompose:
      return ActionMeaning::Kind::kDecompose;
    case symbolic::OnEffectRole::Kind::kSymbolic:
      return ActionMeaning::Kind::kSymbolic;
    case symbolic::OnEffectRole::Kind::kUnsupported:
      break;
  }
  return ActionMeaning::Kind::kUnsupported;
}

}  // namespace

std::vector<ActionMeaning> classifyActions(const symbolic::GroundTask& task, const DomainBinding& binding) {
  // The compositions the binding accepted (a compose fact without a grasp in the scene is an error
  // of the binding, and such a body is no composition here).
  std::map<std::string, symbolic::Composition> compositions;
  for (const auto& [name, body] : binding.bodies()) {
    if (body.kind == SymbolicBody::Kind::kComposed) compositions[name] = {name, body.robot, body.object};
  }
  const symbolic::CompositionLookup lookup = [&](const std::string& name) -> const symbolic::Composition* {
    auto it = compositions.find(name);
    return it == compositions.end() ? nullptr : &it->second;
  };
  std::vector<ActionMeaning> out;
  out.reserve(task.actions().size());
  for (const auto& a : task.actions()) {
    symbolic::OnEffectRole role = symbolic::classifyOnEffects(task, a, binding.onPredicate(), lookup);
    ActionMeaning m;
    m.kind = kindOf(role.kind);
    m.body = std::move(role.body);
    m.robot = std::move(role.robot);
    m.object = std::move(role.object);
    m.from = std::move(role.from);
    m.to = std::move(role.to);
    m.object_position = std::move(role.object_position);
    m.why_unsupported = std::move(role.why_unsupported);
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace asymov::hybrid
