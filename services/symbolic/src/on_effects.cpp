// Classification of ground actions by their effects on `on` facts.
#include "asymov/symbolic/on_effects.h"

#include <utility>

namespace asymov::symbolic {

std::string_view onEffectKindName(OnEffectRole::Kind kind) {
  switch (kind) {
    case OnEffectRole::Kind::kMotion:
      return "motion";
    case OnEffectRole::Kind::kCompose:
      return "compose";
    case OnEffectRole::Kind::kDecompose:
      return "decompose";
    case OnEffectRole::Kind::kSymbolic:
      return "symbolic";
    case OnEffectRole::Kind::kUnsupported:
      return "unsupported";
  }
  return "?";
}

OnEffectRole classifyOnEffects(const GroundTask& task, const GroundAction& action,
                               std::string_view on_predicate, const CompositionLookup& composition) {
  using OnFact = std::pair<std::string, std::string>;  // (body, position)
  std::vector<OnFact> added, deleted;
  auto collect = [&](const std::vector<FactId>& ids, std::vector<OnFact>& out) {
    for (auto id : ids) {
      const auto& f = task.facts()[static_cast<std::size_t>(id)];
      if (f.predicate == on_predicate && f.args.size() == 2) out.emplace_back(f.args[0], f.args[1]);
    }
  };
  collect(action.add, added);
  collect(action.del, deleted);
  OnEffectRole m;
  bool conditional_on = false;
  for (const auto& ce : action.cond) {
    std::vector<OnFact> a, d;
    collect(ce.add, a);
    collect(ce.del, d);
    conditional_on |= !a.empty() || !d.empty();
  }
  auto unsupported = [&](std::string why) {
    m.kind = OnEffectRole::Kind::kUnsupported;
    m.why_unsupported = std::move(why);
    return m;
  };
  if (conditional_on) return unsupported("conditional effects on '" + std::string(on_predicate) + "' facts");
  if (added.empty() && deleted.empty()) {
    m.kind = OnEffectRole::Kind::kSymbolic;
    return m;
  }
  if (added.size() == 1 && deleted.size() == 1 && added[0].first == deleted[0].first) {
    m.kind = OnEffectRole::Kind::kMotion;
    m.body = added[0].first;
    m.from = deleted[0].second;
    m.to = added[0].second;
    return m;
  }
  if (added.size() == 1 && deleted.size() == 2) {
    const Composition* composed = composition(added[0].first);
    if (composed == nullptr)
      return unsupported("two bodies leave their positions but '" + added[0].first + "' is no composition");
    m.kind = OnEffectRole::Kind::kCompose;
    m.body = composed->name;
    m.robot = composed->robot;
    m.object = composed->object;
    m.to = added[0].second;
    for (const auto& [b, p] : deleted) {
      if (b == composed->robot) m.from = p;
      if (b == composed->object) m.object_position = p;
    }
    if (m.from.empty() || m.object_position.empty()) return unsupported("composition parts do not match");
    return m;
  }
  if (added.size() == 2 && deleted.size() == 1) {
    const Composition* composed = composition(deleted[0].first);
    if (composed == nullptr)
      return unsupported("'" + deleted[0].first + "' splits into two bodies but is no composition");
    m.kind = OnEffectRole::Kind::kDecompose;
    m.body = composed->name;
    m.robot = composed->robot;
    m.object = composed->object;
    m.from = deleted[0].second;
    for (const auto& [b, p] : added) {
      if (b == composed->robot) m.to = p;
      if (b == composed->object) m.object_position = p;
    }
    if (m.to.empty() || m.object_position.empty()) return unsupported("decomposition parts do not match");
    return m;
  }
  return unsupported("changes " + std::to_string(added.size() + deleted.size()) + " '" +
                     std::string(on_predicate) +
                     "' facts in a way that is neither a motion, a composition nor a decomposition");
}

std::map<std::string, Composition> declaredCompositions(const GroundTask& task) {
  std::map<std::string, Composition> out;
  for (const auto& fact : task.staticFacts()) {
    if (fact.predicate == "compose" && fact.args.size() == 3)
      out[fact.args[2]] = {fact.args[2], fact.args[0], fact.args[1]};
  }
  return out;
}

}  // namespace asymov::symbolic
