// Conditional obstacles over time, from the facts of a simulated ground plan.
#include "fact_timeline.h"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "asymov/core/diagnostics.h"

#ifdef ASYMOV_PLAN_HAVE_SYMBOLIC
#include "asymov/symbolic/task.h"
#endif

namespace asymov::plan::internal {

bool ObstaclePresence::presentAt(std::size_t i, double t) const {
  // The latest change at or before t (changes need not be time-ordered; later entries win ties).
  bool present = true;
  double latest = -1e308;
  for (const auto& [time, value] : changes_[i]) {
    if (time <= t && time >= latest) latest = time, present = value;
  }
  return present;
}

std::vector<std::string> splitAtom(const std::string& text) {
  std::string s;
  for (char c : text) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto open = s.find('(');
  const auto close = s.rfind(')');
  if (open == std::string::npos || close == std::string::npos || close < open) return {};
  for (std::size_t i = 0; i < open; ++i)
    if (!std::isspace(static_cast<unsigned char>(s[i]))) return {};
  std::istringstream in(s.substr(open + 1, close - open - 1));
  std::vector<std::string> out;
  std::string word;
  while (in >> word) out.push_back(word);
  return out;
}

ObstaclePresence trackObstaclePresence(const PlanFile& plan, std::vector<std::string>& errors) {
  ObstaclePresence presence(plan.obstacles.size());
  std::vector<std::size_t> conditional;
  for (std::size_t i = 0; i < plan.obstacles.size(); ++i)
    if (!plan.obstacles[i].absent_when.empty()) conditional.push_back(i);
  if (conditional.empty()) return presence;
#ifndef ASYMOV_PLAN_HAVE_SYMBOLIC
  for (std::size_t i : conditional)
    errors.push_back("obstacle " + plan.obstacles[i].name + ": cannot evaluate absent_when '" +
                     plan.obstacles[i].absent_when +
                     "' (built without asymov::symbolic); treated as present");
  return presence;
#else
  Diagnostics diagnostics;
  auto task = symbolic::loadTask(plan.domain_file, plan.problem_file, diagnostics);
  if (!task.isOk()) {
    errors.push_back("cannot load domain '" + plan.domain_file + "' / problem '" + plan.problem_file +
                     "' to evaluate conditional obstacles: " + diagnostics.toString());
    return presence;
  }
  const symbolic::GroundTask& gt = **task;
  // Per conditional obstacle: its fluent fact, or a constant truth value for static/unknown atoms.
  struct Tracked {
    std::size_t obstacle;
    std::optional<symbolic::FactId> fact;
    bool constant = false;
  };
  std::vector<Tracked> tracked;
  for (std::size_t i : conditional) {
    const auto& o = plan.obstacles[i];
    auto atom = splitAtom(o.absent_when);
    if (atom.empty()) {
      errors.push_back("obstacle " + o.name + ": absent_when '" + o.absent_when +
                       "' is not an atom '(pred args...)'");
      continue;
    }
    std::vector<std::string> args(atom.begin() + 1, atom.end());
    Tracked t{i, gt.findFact(atom[0], args), false};
    if (!t.fact) t.constant = gt.isStaticFact(atom[0], args);
    tracked.push_back(t);
    const bool present = t.fact ? !gt.initialState().test(*t.fact) : !t.constant;
    presence.set(i, -1e300, present);
  }
  symbolic::State state = gt.initialState();
  for (const auto& action : plan.actions) {
    auto atom = splitAtom(action.pddl);
    std::optional<symbolic::ActionId> id;
    if (!atom.empty()) id = gt.findAction(atom[0], std::vector<std::string>(atom.begin() + 1, atom.end()));
    if (!id || !gt.isApplicable(state, *id)) {
      errors.push_back(std::string("action ") + std::to_string(action.index) + " " + action.pddl + ": " +
                       (id ? "not applicable" : "unknown ground action") +
                       " while tracking conditional obstacles; they stay as they were from here on");
      return presence;
    }
    symbolic::State next = gt.successor(state, *id);
    for (const auto& t : tracked) {
      if (!t.fact) continue;
      const bool before = state.test(*t.fact), after = next.test(*t.fact);
      if (before == after) continue;
      // Fact true -> obstacle gone at the end; fact false -> obstacle back from the start.
      presence.set(t.obstacle, after ? action.end : action.start, !after);
    }
    state = std::move(next);
  }
  return presence;
#endif
}

}  // namespace asymov::plan::internal
