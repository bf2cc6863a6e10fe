// Classification of ground actions by their effects on `on` facts.
#include "asymov/hybrid/action_meaning.h"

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

using OnFact = std::pair<std::string, std::string>;  // (body, position)

ActionMeaning classify(const symbolic::GroundTask& task, const DomainBinding& binding,
                       const symbolic::GroundAction& action) {
  std::vector<OnFact> added, deleted;
  auto collect = [&](const std::vector<symbolic::FactId>& ids, std::vector<OnFact>& out) {
    for (auto id : ids) {
      const auto& f = task.facts()[static_cast<std::size_t>(id)];
      if (f.predicate == binding.onPredicate() && f.args.size() == 2) out.emplace_back(f.args[0], f.args[1]);
    }
  };
  collect(action.add, added);
  collect(action.del, deleted);
  ActionMeaning m;
  bool conditional_on = false;
  for (const auto& ce : action.cond) {
    std::vector<OnFact> a, d;
    collect(ce.add, a);
    collect(ce.del, d);
    conditional_on |= !a.empty() || !d.empty();
  }
  if (conditional_on) {
    m.kind = ActionMeaning::Kind::kUnsupported;
    m.why_unsupported = "conditional effects on 'on' facts";
    return m;
  }
  if (added.empty() && deleted.empty()) {
    m.kind = ActionMeaning::Kind::kSymbolic;
    return m;
  }
  auto unsupported = [&](std::string why) {
    m.kind = ActionMeaning::Kind::kUnsupported;
    m.why_unsupported = std::move(why);
    return m;
  };
  if (added.size() == 1 && deleted.size() == 1 && added[0].first == deleted[0].first) {
    m.kind = ActionMeaning::Kind::kMotion;
    m.body = added[0].first;
    m.from = deleted[0].second;
    m.to = added[0].second;
    return m;
  }
  if (added.size() == 1 && deleted.size() == 2) {
    const SymbolicBody* composed = binding.body(added[0].first);
    if (composed == nullptr || composed->kind != SymbolicBody::Kind::kComposed) {
      return unsupported("two bodies leave their positions but '" + added[0].first + "' is no composition");
    }
    m.kind = ActionMeaning::Kind::kCompose;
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
    const SymbolicBody* composed = binding.body(deleted[0].first);
    if (composed == nullptr || composed->kind != SymbolicBody::Kind::kComposed) {
      return unsupported("'" + deleted[0].first + "' splits into two bodies but is no composition");
    }
    m.kind = ActionMeaning::Kind::kDecompose;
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
  return unsupported("changes " + std::to_string(added.size() + deleted.size()) +
                     " 'on' facts in a way that is "
                     "neither a motion, a composition nor a decomposition");
}

}  // namespace

std::vector<ActionMeaning> classifyActions(const symbolic::GroundTask& task, const DomainBinding& binding) {
  std::vector<ActionMeaning> out;
  out.reserve(task.actions().size());
  for (const auto& a : task.actions()) out.push_back(classify(task, binding, a));
  return out;
}

}  // namespace asymov::hybrid
