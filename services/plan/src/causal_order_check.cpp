// Causal order of the action intervals: achievers end before their consumers start; no action that
// falsifies a precondition overlaps the action that needs it.
#include <cstdio>

#include "number_text.h"
#include "task_checks.h"

namespace asymov::plan::internal {

void checkCausalOrder(const PlanFile& plan, const symbolic::GroundTask& task,
                      const std::vector<symbolic::ActionId>& steps, double tol, const ErrorSink& error) {
  const std::size_t n = steps.size();
  // Per step: the facts it made true and the facts it made false (simulated: conditional effects and
  // re-added facts as they really happen).
  std::vector<std::vector<symbolic::FactId>> made_true(n), made_false(n);
  std::vector<int> last_true(task.numFacts(), -1), last_false(task.numFacts(), -1);
  // Per step: (fact, achiever) of each precondition, positive or negative.
  symbolic::State state = task.initialState();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& ground = task.actions()[static_cast<std::size_t>(steps[i])];
    const PlanAction& a = plan.actions[i];
    auto needs = [&](symbolic::FactId f, const std::vector<int>& achiever, bool positive) {
      const int j = achiever[static_cast<std::size_t>(f)];
      if (j < 0) return;
      const PlanAction& b = plan.actions[static_cast<std::size_t>(j)];
      if (a.start < b.end - tol)
        error(actionLabel(plan, i) + ": starts at t=" + num(a.start) + " before " +
              actionLabel(plan, static_cast<std::size_t>(j)) + " ends at t=" + num(b.end) +
              ", which makes its " + "precondition " + (positive ? "" : "(not ") +
              task.facts()[static_cast<std::size_t>(f)].toString() + (positive ? "" : ")") + " true");
    };
    for (auto f : ground.pre) needs(f, last_true, true);
    for (auto f : ground.neg_pre) needs(f, last_false, false);
    const symbolic::State next = task.successor(state, steps[i]);
    for (std::size_t f = 0; f < task.numFacts(); ++f) {
      const auto id = static_cast<symbolic::FactId>(f);
      if (state.test(id) == next.test(id)) continue;
      if (next.test(id)) {
        made_true[i].push_back(id);
        last_true[f] = static_cast<int>(i);
      } else {
        made_false[i].push_back(id);
        last_false[f] = static_cast<int>(i);
      }
    }
    state = next;
  }
  // Threats: k makes false what i needs (or true what i needs false) while i runs.
  std::vector<std::vector<int>> falsifiers(task.numFacts()), verifiers(task.numFacts());
  for (std::size_t k = 0; k < n; ++k) {
    for (auto f : made_false[k]) falsifiers[static_cast<std::size_t>(f)].push_back(static_cast<int>(k));
    for (auto f : made_true[k]) verifiers[static_cast<std::size_t>(f)].push_back(static_cast<int>(k));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto& ground = task.actions()[static_cast<std::size_t>(steps[i])];
    const PlanAction& a = plan.actions[i];
    auto threatened = [&](symbolic::FactId f, const std::vector<std::vector<int>>& by, const char* how) {
      for (int k : by[static_cast<std::size_t>(f)]) {
        if (static_cast<std::size_t>(k) == i) continue;
        const PlanAction& b = plan.actions[static_cast<std::size_t>(k)];
        if (b.start < a.end - tol && a.start < b.end - tol)
          error(actionLabel(plan, i) + " [t=" + num(a.start) + ", " + num(a.end) + "] overlaps " +
                actionLabel(plan, static_cast<std::size_t>(k)) + " [t=" + num(b.start) + ", " + num(b.end) +
                "], which makes its precondition " + task.facts()[static_cast<std::size_t>(f)].toString() +
                " " + how);
      }
    };
    for (auto f : ground.pre) threatened(f, falsifiers, "false");
    for (auto f : ground.neg_pre) threatened(f, verifiers, "true");
    // Numeric fluents: overlapping actions must not change a variable the other uses.
    for (std::size_t k = i + 1; k < n; ++k) {
      const PlanAction& b = plan.actions[k];
      if (!(b.start < a.end - tol && a.start < b.end - tol)) continue;
      const auto v = task.numericConflict(ground, task.actions()[static_cast<std::size_t>(steps[k])]);
      if (v >= 0)
        error(actionLabel(plan, i) + " [t=" + num(a.start) + ", " + num(a.end) + "] overlaps " +
              actionLabel(plan, k) + " [t=" + num(b.start) + ", " + num(b.end) + "], and one changes " +
              task.numericVarNames()[static_cast<std::size_t>(v)] + " while the other uses it");
    }
  }
}

}  // namespace asymov::plan::internal
