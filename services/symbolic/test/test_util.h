// Helpers shared by the symbolic tests: load tasks from inline PDDL text, simulate plans.
#pragma once

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "asymov/symbolic/task.h"

namespace asymov::symbolic::testing {

inline std::shared_ptr<const GroundTask> loadText(const std::string& domain, const std::string& problem) {
  Diagnostics d;
  auto t = loadTaskFromText(domain, "domain.pddl", problem, "problem.pddl", d);
  EXPECT_TRUE(t.isOk()) << d.toString();
  return t.isOk() ? *t : nullptr;
}

// Errors reported for a domain/problem pair (empty when it loads).
inline std::string loadErrors(const std::string& domain, const std::string& problem) {
  Diagnostics d;
  auto t = loadTaskFromText(domain, "domain.pddl", problem, "problem.pddl", d);
  EXPECT_EQ(t.isOk(), d.empty());
  return d.toString();
}

// Applies a plan through GroundTask::successor; true if every step was applicable and the goal holds.
inline bool simulates(const GroundTask& t, const std::vector<ActionId>& plan) {
  State s = t.initialState();
  for (ActionId a : plan) {
    if (!t.isApplicable(s, a)) return false;
    s = t.successor(s, a);
  }
  return t.isGoal(s);
}

}  // namespace asymov::symbolic::testing
