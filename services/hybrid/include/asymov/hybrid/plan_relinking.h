// Plan re-linking: after actions are taken out of a symbolic plan, the bodies' chains of positions
// are broken (the motion after a removed one starts where the body no longer is; the grasp of an
// object that was never moved names the position it was put down at). PlanRelinker mends them: an
// action whose `on` preconditions name positions their bodies no longer hold is re-grounded with the
// positions the bodies do hold (same schema, every other argument unchanged); a motion to where its
// body already is is dropped. Nothing about the domain is built in but the `on` predicate.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "asymov/hybrid/action_meaning.h"
#include "asymov/hybrid/domain_binding.h"
#include "asymov/symbolic/task.h"

namespace asymov::hybrid {

struct RelinkedPlan {
  std::vector<symbolic::ActionId> actions;
  std::vector<std::size_t> origin;  // per action: the index, in the plan given, of the action it stands for
  int holding = 0;                  // robots holding an object at the end (composed bodies `on` somewhere)
};

class PlanRelinker {
 public:
  PlanRelinker(const symbolic::GroundTask& task, const DomainBinding& binding,
               const std::vector<ActionMeaning>& meanings);

  // `actions` from the initial state, re-linked where an action is not applicable; nullopt when an
  // action cannot be re-linked or the goal does not hold at the end.
  std::optional<RelinkedPlan> relink(const std::vector<symbolic::ActionId>& actions) const;
  // Robots holding an object in `s`: composed bodies `on` a position.
  int holding(const symbolic::State& s) const;

 private:
  // Where `body` is in `s` (its `on` position), or nullptr.
  const std::string* positionOf(const symbolic::State& s, const std::string& body) const;

  const symbolic::GroundTask& task_;
  const DomainBinding& binding_;
  const std::vector<ActionMeaning>& meanings_;
  // Per body: its `on` facts and their positions.
  std::map<std::string, std::vector<std::pair<symbolic::FactId, std::string>>> on_facts_;
};

}  // namespace asymov::hybrid
