// Hand-checked h_add / h_max / h_FF values, helpful actions, cost overrides and dead ends on tiny
// hand-built tasks.
#include "asymov/symbolic/heuristic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "test_util.h"

namespace asymov::symbolic {
namespace {

GroundAction act(std::string name, std::vector<FactId> pre, std::vector<FactId> add, double cost) {
  GroundAction a;
  a.name = std::move(name);
  a.pre = std::move(pre);
  a.add = std::move(add);
  a.cost = cost;
  return a;
}

// facts a=0 b=1 c=2 d=3 g=4 h=5; init {a}; goal {c, d}.
std::shared_ptr<const GroundTask> diamondTask() {
  GroundTaskData d;
  for (const char* n : {"a", "b", "c", "d", "g", "h"}) d.facts.push_back({n, {}});
  d.actions.push_back(act("a-to-b", {0}, {1}, 1));      // A0
  d.actions.push_back(act("b-to-c", {1}, {2}, 2));      // A1
  d.actions.push_back(act("b-to-d", {1}, {3}, 3));      // A2
  d.actions.push_back(act("a-to-d", {0}, {3}, 10));     // A3
  d.actions.push_back(act("cd-to-g", {2, 3}, {4}, 1));  // A4 (irrelevant)
  d.actions.push_back(act("g-to-h", {4}, {5}, 1));      // A5 (irrelevant)
  d.init = {0};
  d.goal_pre = {2, 3};
  d.uses_action_costs = true;
  return std::make_shared<GroundTask>(std::move(d));
}

TEST(Heuristics, HandCheckedValues) {
  auto t = diamondTask();
  HMaxHeuristic hmax(t);
  HAddHeuristic hadd(t);
  FFHeuristic hff(t);
  // b=1, c=3, d=min(1+3, 10)=4.
  EXPECT_DOUBLE_EQ(hmax.evaluate(t->initialState()).h, 4);
  EXPECT_DOUBLE_EQ(hadd.evaluate(t->initialState()).h, 7);  // counts b twice
  auto ff = hff.evaluate(t->initialState());
  EXPECT_DOUBLE_EQ(ff.h, 6);  // {a-to-b, b-to-c, b-to-d}
  EXPECT_FALSE(ff.dead_end);
  std::vector<ActionId> rp = ff.relaxed_plan;
  ASSERT_EQ(rp.size(), 3u);
  EXPECT_EQ(rp[0], 0);  // a-to-b comes first in relaxed order
  std::sort(rp.begin(), rp.end());
  EXPECT_EQ(rp, (std::vector<ActionId>{0, 1, 2}));
  EXPECT_EQ(ff.helpful_actions, (std::vector<ActionId>{0}));
  EXPECT_DOUBLE_EQ(hadd.factCost(3), 4);
}

TEST(Heuristics, FactCostBeyondTheGoalsResumesTheExploration) {
  auto t = diamondTask();
  HAddHeuristic hadd(t);
  HMaxHeuristic hmax(t);
  EXPECT_DOUBLE_EQ(hadd.evaluate(t->initialState()).h, 7);
  EXPECT_DOUBLE_EQ(hadd.factCost(5), 9);  // h = g + 1 = (c + d + 1) + 1
  EXPECT_DOUBLE_EQ(hadd.factCost(4), 8);
  EXPECT_DOUBLE_EQ(hmax.evaluate(t->initialState()).h, 4);
  EXPECT_DOUBLE_EQ(hmax.factCost(5), 6);                 // max(3, 4) + 1 + 1
  std::vector<double> costs{1, 2, 3, 10, kInfinity, 1};  // cd-to-g unusable
  EXPECT_DOUBLE_EQ(hadd.value(t->initialState(), costs), 7);
  EXPECT_TRUE(std::isinf(hadd.factCost(5)));
  FFHeuristic hff(t);
  EXPECT_DOUBLE_EQ(hff.value(t->initialState()), 6);
  EXPECT_DOUBLE_EQ(hff.factCost(5), 9);  // h_add costs underlie h_FF
}

TEST(Heuristics, CostTypes) {
  auto t = diamondTask();
  FFHeuristic unit(t, CostType::kUnit);
  HAddHeuristic add_unit(t, CostType::kUnit);
  FFHeuristic plus(t, CostType::kPlusOne);
  EXPECT_DOUBLE_EQ(add_unit.evaluate(t->initialState()).h, 3);  // c=2, d=1 via a-to-d
  EXPECT_DOUBLE_EQ(unit.evaluate(t->initialState()).h, 3);      // a-to-b, b-to-c, a-to-d
  EXPECT_DOUBLE_EQ(plus.evaluate(t->initialState()).h, 9);      // (1+1)+(2+1)+(3+1)
}

TEST(Heuristics, CostOverrideIsTheDynamicHeuristic) {
  auto t = diamondTask();
  std::vector<double> costs{1, 2, kInfinity, 10, 1, 1};  // b-to-d unusable
  FFHeuristic hff(t);
  HAddHeuristic hadd(t);
  HMaxHeuristic hmax(t);
  auto r = hff.evaluate(t->initialState(), costs);
  EXPECT_DOUBLE_EQ(r.h, 13);
  std::vector<ActionId> helpful = r.helpful_actions;
  std::sort(helpful.begin(), helpful.end());
  EXPECT_EQ(helpful, (std::vector<ActionId>{0, 3}));
  EXPECT_DOUBLE_EQ(hadd.evaluate(t->initialState(), costs).h, 13);
  EXPECT_DOUBLE_EQ(hmax.evaluate(t->initialState(), costs).h, 10);
  // Raising a cost instead of forbidding: b-to-d at 20 -> a-to-d (10) is better.
  std::vector<double> raised{1, 2, 20, 10, 1, 1};
  EXPECT_DOUBLE_EQ(hff.evaluate(t->initialState(), raised).h, 13);
  // The same instance without override is back to the task's costs.
  EXPECT_DOUBLE_EQ(hff.evaluate(t->initialState()).h, 6);
}

TEST(Heuristics, DeadEndsAndGoalStates) {
  auto t = diamondTask();
  FFHeuristic hff(t);
  std::vector<double> costs{1, kInfinity, 3, 10, 1, 1};  // c unreachable
  auto r = hff.evaluate(t->initialState(), costs);
  EXPECT_TRUE(r.dead_end);
  EXPECT_TRUE(std::isinf(r.h));
  State goal(t->numFacts());
  goal.set(2);
  goal.set(3);
  auto g = hff.evaluate(goal);
  EXPECT_DOUBLE_EQ(g.h, 0);
  EXPECT_TRUE(g.relaxed_plan.empty());
  State mid(t->numFacts());
  mid.set(1);
  mid.set(2);
  EXPECT_DOUBLE_EQ(hff.evaluate(mid).h, 3);  // only b-to-d left
  EXPECT_EQ(hff.evaluate(mid).helpful_actions, (std::vector<ActionId>{2}));
}

TEST(Heuristics, ConditionalEffectsAreRelaxedPerEffect) {
  // facts: key=0 door=1 inside=2. "push" (no pre) adds inside when door is open; "open" needs key.
  GroundTaskData d;
  for (const char* n : {"key", "door", "inside"}) d.facts.push_back({n, {}});
  GroundAction push;
  push.name = "push";
  push.cost = 1;
  push.cond.push_back({{1}, {}, {2}, {}});
  d.actions.push_back(push);
  d.actions.push_back(act("open", {0}, {1}, 1));
  d.init = {0};
  d.goal_pre = {2};
  auto t = std::make_shared<GroundTask>(std::move(d));
  HAddHeuristic hadd(t);
  FFHeuristic hff(t);
  EXPECT_DOUBLE_EQ(hadd.evaluate(t->initialState()).h, 2);
  auto r = hff.evaluate(t->initialState());
  EXPECT_DOUBLE_EQ(r.h, 2);
  EXPECT_EQ(r.helpful_actions, (std::vector<ActionId>{1}));  // push does nothing yet
  // And successor honours the condition.
  State s = t->successor(t->initialState(), 0);
  EXPECT_FALSE(s.test(2));
  s = t->successor(t->successor(s, 1), 0);
  EXPECT_TRUE(s.test(2));
}

TEST(Heuristics, BatchEqualsSingle) {
  auto t = diamondTask();
  FFHeuristic hff(t);
  State mid(t->numFacts());
  mid.set(1);
  std::vector<State> states{t->initialState(), mid};
  auto batch = hff.evaluateBatch(states);
  ASSERT_EQ(batch.size(), 2u);
  EXPECT_DOUBLE_EQ(batch[0].h, hff.evaluate(states[0]).h);
  EXPECT_DOUBLE_EQ(batch[1].h, 5);  // b-to-c + b-to-d
}

TEST(Heuristics, OneInstancePerThreadOnASharedTask) {
  Diagnostics d;
  auto t = loadTask(std::string(ASYMOV_PROBLEMS_DIR) + "/ipc/logistics00/domain.pddl",
                    std::string(ASYMOV_PROBLEMS_DIR) + "/ipc/logistics00/problogistics-8-0.pddl", d);
  ASSERT_TRUE(t.isOk()) << d.toString();
  // States along a random-ish walk, evaluated by two threads and compared with one thread.
  std::vector<State> states{(*t)->initialState()};
  std::vector<ActionId> app;
  for (int i = 0; i < 40; ++i) {
    (*t)->applicable(states.back(), app);
    ASSERT_FALSE(app.empty());
    states.push_back((*t)->successor(states.back(), app[static_cast<std::size_t>(i * 7) % app.size()]));
  }
  FFHeuristic reference(*t);
  std::vector<double> expected;
  for (const auto& s : states) expected.push_back(reference.evaluate(s).h);
  std::vector<double> got_a(states.size()), got_b(states.size());
  auto work = [&](std::vector<double>& out) {
    FFHeuristic h(*t);
    for (int rep = 0; rep < 5; ++rep)
      for (std::size_t i = 0; i < states.size(); ++i) out[i] = h.evaluate(states[i]).h;
  };
  std::thread a(work, std::ref(got_a)), b(work, std::ref(got_b));
  a.join();
  b.join();
  EXPECT_EQ(got_a, expected);
  EXPECT_EQ(got_b, expected);
  EXPECT_GT(expected.front(), 0);
}

}  // namespace
}  // namespace asymov::symbolic
