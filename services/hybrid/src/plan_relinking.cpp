// Re-linking of a symbolic plan whose bodies' position chains were broken by removed actions.
#include "asymov/hybrid/plan_relinking.h"

#include <algorithm>

namespace asymov::hybrid {

PlanRelinker::PlanRelinker(const symbolic::GroundTask& task, const DomainBinding& binding,
                           const std::vector<ActionMeaning>& meanings)
    : task_(task), binding_(binding), meanings_(meanings) {
  const auto& facts = task.facts();
  for (std::size_t f = 0; f < facts.size(); ++f) {
    if (facts[f].predicate != binding.onPredicate() || facts[f].args.size() != 2) continue;
    on_facts_[facts[f].args[0]].emplace_back(static_cast<symbolic::FactId>(f), facts[f].args[1]);
  }
}

const std::string* PlanRelinker::positionOf(const symbolic::State& s, const std::string& body) const {
  auto it = on_facts_.find(body);
  if (it == on_facts_.end()) return nullptr;
  for (const auto& [fact, position] : it->second) {
    if (s.test(fact)) return &position;
  }
  return nullptr;
}

int PlanRelinker::holding(const symbolic::State& s) const {
  int count = 0;
  for (const auto& [name, facts] : on_facts_) {
    const SymbolicBody* b = binding_.body(name);
    if (b == nullptr || b->kind != SymbolicBody::Kind::kComposed) continue;
    count += static_cast<int>(
        std::count_if(facts.begin(), facts.end(), [&](const auto& f) { return s.test(f.first); }));
  }
  return count;
}

std::optional<RelinkedPlan> PlanRelinker::relink(const std::vector<symbolic::ActionId>& actions) const {
  RelinkedPlan out;
  symbolic::State s = task_.initialState();
  const auto& facts = task_.facts();
  for (std::size_t i = 0; i < actions.size(); ++i) {
    symbolic::ActionId a = actions[i];
    if (!task_.isApplicable(s, a)) {
      const symbolic::GroundAction& ga = task_.actions()[static_cast<std::size_t>(a)];
      if (!s.testNone(ga.neg_pre)) return std::nullopt;
      std::vector<std::string> args = ga.args;
      bool drop = false;
      for (auto f : ga.pre) {
        if (s.test(f)) continue;
        const symbolic::FactInfo& fact = facts[static_cast<std::size_t>(f)];
        if (fact.predicate != binding_.onPredicate() || fact.args.size() != 2) return std::nullopt;
        const std::string* now = positionOf(s, fact.args[0]);
        if (now == nullptr) return std::nullopt;
        // A motion of the body to where it already is: nothing left to do.
        const ActionMeaning& m = meanings_[static_cast<std::size_t>(a)];
        if (m.kind == ActionMeaning::Kind::kMotion && m.body == fact.args[0] && m.to == *now) {
          drop = true;
          break;
        }
        std::replace(args.begin(), args.end(), fact.args[1], *now);
      }
      if (drop) continue;
      auto relinked = task_.findAction(ga.name, args);
      if (!relinked || !task_.isApplicable(s, *relinked)) return std::nullopt;
      a = *relinked;
    }
    out.actions.push_back(a);
    out.origin.push_back(i);
    s = task_.successor(s, a);
  }
  if (!task_.isGoal(s)) return std::nullopt;
  out.holding = holding(s);
  return out;
}

}  // namespace asymov::hybrid
