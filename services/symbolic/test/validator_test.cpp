// The independent validator: accepts good plans with the right cost, rejects each kind of broken
// plan with the failing step, handles conditional effects and quantifiers; plan-file parsing.
#include "asymov/symbolic/validator.h"

#include <gtest/gtest.h>

#include "asymov/symbolic/search.h"
#include "test_util.h"

namespace asymov::symbolic {
namespace {

const std::string kIpc = std::string(ASYMOV_PROBLEMS_DIR) + "/ipc";

ValidationResult check(const std::string& dir, const std::string& domain, const std::string& problem,
                       std::vector<std::string> steps) {
  Diagnostics d;
  auto r = validatePlan(kIpc + "/" + dir + "/" + domain, kIpc + "/" + dir + "/" + problem, steps, d);
  EXPECT_TRUE(d.empty()) << d.toString();
  return r;
}

std::vector<std::string> gripperPlan() {
  return {"(pick ball1 rooma left)", "(pick ball2 rooma right)", "(move rooma roomb)",
          "(drop ball1 roomb left)", "(drop ball2 roomb right)", "(move roomb rooma)",
          "(pick ball3 rooma left)", "(pick ball4 rooma right)", "(move rooma roomb)",
          "(drop ball3 roomb left)", "(drop ball4 roomb right)"};
}

TEST(Validator, AcceptsAValidPlan) {
  auto r = check("gripper", "domain.pddl", "prob01.pddl", gripperPlan());
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_DOUBLE_EQ(r.cost, 11);
}

TEST(Validator, RejectsBrokenPlans) {
  auto plan = gripperPlan();
  plan.erase(plan.begin() + 2);  // no move: drop in roomb while robby is in rooma
  auto r = check("gripper", "domain.pddl", "prob01.pddl", plan);
  EXPECT_FALSE(r.valid);
  EXPECT_EQ(r.failed_step, 2);
  EXPECT_NE(r.message.find("step 3 (drop ball1 roomb left): precondition not satisfied: (at-robby roomb)"),
            std::string::npos)
      << r.message;

  auto short_plan = gripperPlan();
  short_plan.pop_back();
  r = check("gripper", "domain.pddl", "prob01.pddl", short_plan);
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.message.find("goal not satisfied after the plan: (at ball4 roomb) does not hold"),
            std::string::npos)
      << r.message;

  r = check("gripper", "domain.pddl", "prob01.pddl", {"(fly rooma roomb)"});
  EXPECT_NE(r.message.find("unknown action 'fly'"), std::string::npos) << r.message;
  r = check("gripper", "domain.pddl", "prob01.pddl", {"(move rooma)"});
  EXPECT_NE(r.message.find("takes 2 arguments, got 1"), std::string::npos) << r.message;
  r = check("gripper", "domain.pddl", "prob01.pddl", {"(move rooma roomc)"});
  EXPECT_NE(r.message.find("unknown object 'roomc'"), std::string::npos) << r.message;
}

TEST(Validator, ChecksTypes) {
  // briefcase: put-in ?x - portable; passing a location is a type error.
  Diagnostics d;
  std::vector<std::string> plan{"(put-in home home)"};
  auto dir = kIpc + "/briefcaseworld/";
  auto r = validatePlan(dir + "domain.pddl", dir + "pfile1.pddl", plan, d);
  EXPECT_FALSE(r.valid);
  EXPECT_TRUE(r.message.find("does not have the type") != std::string::npos ||
              r.message.find("unknown object") != std::string::npos)
      << r.message;
}

TEST(Validator, ConditionalEffectsAndActionCosts) {
  // Solve then validate; then break the plan by dropping the first step.
  for (auto [dir, dom, prob] : {std::tuple{"briefcaseworld", "domain.pddl", "pfile3.pddl"},
                                std::tuple{"miconic-simpleadl", "domain.pddl", "s5-0.pddl"},
                                std::tuple{"elevators-sat08-strips", "p01-domain.pddl", "p01.pddl"}}) {
    Diagnostics d;
    auto t = loadTask(kIpc + "/" + dir + "/" + dom, kIpc + "/" + dir + "/" + prob, d);
    ASSERT_TRUE(t.isOk()) << d.toString();
    auto res = search(*t, {}, Deadline::in(std::chrono::seconds(30)));
    ASSERT_TRUE(res.status.isOk()) << dir;
    std::vector<std::string> steps;
    for (auto a : res.plan) steps.push_back((*t)->actions()[static_cast<std::size_t>(a)].toString());
    auto r = check(dir, dom, prob, steps);
    EXPECT_TRUE(r.valid) << dir << ": " << r.message;
    EXPECT_DOUBLE_EQ(r.cost, res.cost) << dir;
    steps.erase(steps.begin());
    EXPECT_FALSE(check(dir, dom, prob, steps).valid) << dir;
  }
}

TEST(Validator, ElevatorCostIsTheMetric) {
  // p01: fast0 at n8 moves to n6: travel-fast n6 n8.
  auto r = check("elevators-sat08-strips", "p01-domain.pddl", "p01.pddl", {"(move-down-fast fast0 n8 n6)"});
  EXPECT_FALSE(r.valid);  // goal not reached
  EXPECT_NE(r.message.find("goal not satisfied"), std::string::npos) << r.message;
  EXPECT_GT(r.cost, 0);
}

TEST(PlanFile, ParsesIpcFormatAndReportsLines) {
  Diagnostics d;
  auto steps = parsePlanText("; header\n(Pick Ball1  rooma left)\n\n0: (move rooma roomb) [1]\n; cost = 2\n",
                             "p.plan", d);
  ASSERT_TRUE(steps.isOk()) << d.toString();
  EXPECT_EQ(*steps, (std::vector<std::string>{"(pick ball1 rooma left)", "(move rooma roomb)"}));
  Diagnostics bad;
  auto broken = parsePlanText("(pick a b)\npick c d\n(a (b))\n", "p.plan", bad);
  EXPECT_FALSE(broken.isOk());
  ASSERT_EQ(bad.size(), 2u);
  EXPECT_EQ(bad.items()[0].toString(),
            "p.plan:2:1: expected a plan step like (action arg ...), got 'pick c d'");
  EXPECT_EQ(bad.items()[1].line, 3);
}

}  // namespace
}  // namespace asymov::symbolic
