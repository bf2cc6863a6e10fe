// Numeric fluents (PDDL 2.1 level 2): parsing, grounding (static functions folded, metric-only
// variables dropped, action costs from a linear metric), successor semantics, the interval
// relaxation in the heuristics, search, the validator, and the IPC 2002 numeric domains.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "asymov/symbolic/heuristic.h"
#include "asymov/symbolic/search.h"
#include "asymov/symbolic/validator.h"
#include "test_util.h"

namespace asymov::symbolic {
namespace {

using testing::loadErrors;
using testing::loadText;
using testing::simulates;

// A truck on a line of three towns: driving costs fuel (distance * rate), the tank holds 5, only
// town b has a pump. Reaching c from a (3 + 4 = 7 units, 3 in the tank) needs a refuel at b.
const char* kFuelDomain = R"(
(define (domain fuel)
  (:requirements :typing :fluents)
  (:types town)
  (:predicates (at ?t - town) (road ?x ?y - town) (pump ?t - town))
  (:functions (fuel) (capacity) (distance ?x ?y - town) (rate) (fuel-used) (refuels))
  (:action drive :parameters (?x ?y - town)
    :precondition (and (at ?x) (road ?x ?y) (>= (fuel) (* (distance ?x ?y) (rate))))
    :effect (and (not (at ?x)) (at ?y) (decrease (fuel) (* (distance ?x ?y) (rate)))
                 (increase (fuel-used) (* (distance ?x ?y) (rate)))))
  (:action refuel :parameters (?t - town)
    :precondition (and (at ?t) (pump ?t) (< (fuel) (capacity)))
    :effect (and (assign (fuel) (capacity)) (increase (refuels) 1))))
)";
const char* kFuelProblem = R"(
(define (problem go) (:domain fuel)
  (:objects a b c - town)
  (:init (at a) (road a b) (road b c) (road b a) (road c b) (pump b)
         (= (fuel) 3) (= (capacity) 5) (= (rate) 1) (= (fuel-used) 0) (= (refuels) 0)
         (= (distance a b) 3) (= (distance b c) 4) (= (distance b a) 3) (= (distance c b) 4))
  (:goal (at c))
  (:metric minimize (+ (fuel-used) (* 10 (refuels)))))
)";

std::optional<ActionId> action(const GroundTask& t, const std::string& name, std::vector<std::string> args) {
  return t.findAction(name, args);
}

TEST(Numeric, GroundingFoldsStaticFunctionsAndDropsMetricOnlyVariables) {
  auto t = loadText(kFuelDomain, kFuelProblem);
  ASSERT_TRUE(t);
  // (fuel) is read by conditions; (fuel-used) and (refuels) only feed the metric; the others are static.
  ASSERT_EQ(t->numNumericVars(), 1u);
  EXPECT_EQ(t->numericVarNames()[0], "(fuel)");
  EXPECT_DOUBLE_EQ(t->numericValue(t->initialState(), 0), 3);
  auto drive = action(*t, "drive", {"a", "b"});
  ASSERT_TRUE(drive);
  const auto& d = t->actions()[static_cast<std::size_t>(*drive)];
  ASSERT_EQ(d.num_pre.size(), 1u);
  ASSERT_EQ(d.num_eff.size(), 1u);  // the (fuel-used) effect is gone
  EXPECT_EQ(d.num_eff[0].amount.op, NumericExpr::Op::kConst);
  EXPECT_DOUBLE_EQ(d.num_eff[0].amount.value, 3);
  // Costs from the metric: fuel-used + 10 * refuels.
  EXPECT_TRUE(t->usesActionCosts());
  EXPECT_DOUBLE_EQ(d.cost, 3);
  EXPECT_DOUBLE_EQ(t->actions()[static_cast<std::size_t>(*action(*t, "refuel", {"b"}))].cost, 10);
  // No road a-c: never grounded; its distance has no value either.
  EXPECT_FALSE(action(*t, "drive", {"a", "c"}));
}

TEST(Numeric, SuccessorsApplyEffectsAndConditionsGateApplicability) {
  auto t = loadText(kFuelDomain, kFuelProblem);
  ASSERT_TRUE(t);
  ActionId ab = *action(*t, "drive", {"a", "b"}), bc = *action(*t, "drive", {"b", "c"});
  ActionId refuel = *action(*t, "refuel", {"b"});
  State s = t->initialState();
  EXPECT_FALSE(t->isApplicable(s, refuel));  // not at b
  ASSERT_TRUE(t->isApplicable(s, ab));
  s = t->successor(s, ab);
  EXPECT_DOUBLE_EQ(t->numericValue(s, 0), 0);
  EXPECT_FALSE(t->isApplicable(s, bc));  // 0 < 4
  ASSERT_TRUE(t->isApplicable(s, refuel));
  State full = t->successor(s, refuel);
  EXPECT_DOUBLE_EQ(t->numericValue(full, 0), 5);
  EXPECT_FALSE(t->isApplicable(full, refuel));  // (< 5 5) is false
  EXPECT_TRUE(t->isApplicable(full, bc));
  EXPECT_TRUE(simulates(*t, {ab, refuel, bc}));
  EXPECT_FALSE(simulates(*t, {ab, bc}));
  // Same facts, other fuel: different states.
  EXPECT_NE(s, full);
  EXPECT_NE(s.hash(), full.hash());
}

TEST(Numeric, HeuristicSeesTheRefuelThatTheGoalNeeds) {
  auto t = loadText(kFuelDomain, kFuelProblem);
  ASSERT_TRUE(t);
  FFHeuristic ff(t, CostType::kUnit);
  HeuristicResult r = ff.evaluate(t->initialState());
  ASSERT_FALSE(r.dead_end);
  // drive a b, drive b c, and the refuel that makes (>= (fuel) 4) reachable (3 in the tank).
  EXPECT_DOUBLE_EQ(r.h, 3);
  std::vector<std::string> names;
  for (ActionId a : r.relaxed_plan) names.push_back(t->actions()[static_cast<std::size_t>(a)].toString());
  EXPECT_NE(std::find(names.begin(), names.end(), "(refuel b)"), names.end());
  HMaxHeuristic hmax(t, CostType::kUnit);
  EXPECT_DOUBLE_EQ(hmax.value(t->initialState()), 3);  // drive, refuel, drive in sequence
}

TEST(Numeric, ATankTooSmallLeavesNoPlan) {
  // A 3-unit tank never holds the 4 units b-c needs: the search exhausts the space and says so.
  std::string problem = kFuelProblem;
  problem.replace(problem.find("(= (capacity) 5)"), 16, "(= (capacity) 3)");
  auto t = loadText(kFuelDomain, problem);
  ASSERT_TRUE(t);
  SearchOptions options;
  options.algorithm = SearchOptions::Algorithm::kWAstar;
  auto result = search(t, options, Deadline::never());
  EXPECT_EQ(result.status.code(), StatusCode::kNotFound) << result.status.toString();
}

TEST(Numeric, EverySearchFindsAValidatedPlan) {
  using A = SearchOptions::Algorithm;
  for (auto algorithm : {A::kEhc, A::kGbfs, A::kWAstar, A::kLama}) {
    auto t = loadText(kFuelDomain, kFuelProblem);
    ASSERT_TRUE(t);
    SearchOptions options;
    options.algorithm = algorithm;
    auto result = search(t, options, Deadline::never());
    ASSERT_TRUE(result.status.isOk()) << static_cast<int>(algorithm) << " " << result.status.toString();
    std::vector<std::string> steps;
    for (ActionId a : result.plan) steps.push_back(t->actions()[static_cast<std::size_t>(a)].toString());
    EXPECT_EQ(steps, (std::vector<std::string>{"(drive a b)", "(refuel b)", "(drive b c)"}));
    Diagnostics d;
    auto v = validatePlanText(kFuelDomain, "domain.pddl", kFuelProblem, "problem.pddl", steps, d);
    EXPECT_TRUE(v.valid) << v.message << d.toString();
    EXPECT_TRUE(v.has_metric);
    EXPECT_DOUBLE_EQ(v.metric_value, 7 + 10);
  }
}

TEST(Numeric, ValidatorNamesTheFailingComparisonWithItsValues) {
  Diagnostics d;
  std::vector<std::string> steps{"(drive a b)", "(drive b c)"};
  auto v = validatePlanText(kFuelDomain, "domain.pddl", kFuelProblem, "problem.pddl", steps, d);
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.failed_step, 1);
  EXPECT_NE(v.message.find("(>= (fuel) (* (distance b c) (rate))) [0 >= 4 is false]"), std::string::npos)
      << v.message;
}

TEST(Numeric, UndefinedValuesSatisfyNoConditionAndBlockEffectsThatReadThem) {
  std::string problem = kFuelProblem;
  problem.replace(problem.find("(= (fuel) 3)"), 12, "");
  auto t = loadText(kFuelDomain, problem);
  ASSERT_TRUE(t);
  EXPECT_TRUE(std::isnan(t->numericValue(t->initialState(), 0)));
  EXPECT_FALSE(t->isApplicable(t->initialState(), *action(*t, "drive", {"a", "b"})));
  SearchOptions options;
  auto result = search(t, options, Deadline::never());
  EXPECT_EQ(result.status.code(), StatusCode::kNotFound);
  Diagnostics d;
  std::vector<std::string> steps{"(drive a b)"};
  auto v = validatePlanText(kFuelDomain, "domain.pddl", problem, "problem.pddl", steps, d);
  EXPECT_FALSE(v.valid);
  EXPECT_NE(v.message.find("(fuel) has no value"), std::string::npos) << v.message;
}

TEST(Numeric, NumericGoalsAndScaleEffects) {
  const char* domain = R"(
(define (domain bank) (:requirements :numeric-fluents)
  (:functions (money))
  (:action work :parameters () :precondition (< (money) 100) :effect (increase (money) 30))
  (:action invest :parameters () :precondition (>= (money) 50) :effect (scale-up (money) 2))
  (:action spend :parameters () :precondition (> (money) 0) :effect (scale-down (money) 2)))
)";
  const char* problem = R"(
(define (problem rich) (:domain bank) (:init (= (money) 0)) (:goal (and (>= (money) 240) (<= (money) 250))))
)";
  auto t = loadText(domain, problem);
  ASSERT_TRUE(t);
  ASSERT_EQ(t->goalNumericConditions().size(), 2u);
  FFHeuristic ff(t, CostType::kUnit);
  EXPECT_FALSE(ff.evaluate(t->initialState()).dead_end);
  SearchOptions options;
  options.algorithm = SearchOptions::Algorithm::kWAstar;
  auto result = search(t, options, Deadline::never());
  ASSERT_TRUE(result.status.isOk()) << result.status.toString();
  std::vector<std::string> steps;
  for (ActionId a : result.plan) steps.push_back(t->actions()[static_cast<std::size_t>(a)].toString());
  Diagnostics d;
  auto v = validatePlanText(domain, "domain.pddl", problem, "problem.pddl", steps, d);
  EXPECT_TRUE(v.valid) << v.message;
  EXPECT_EQ(steps.size(), 4u);  // work, work (60), invest (120), invest (240)
}

TEST(Numeric, InputErrorsNameTheConstruct) {
  std::string no_req = kFuelDomain;
  no_req.replace(no_req.find(":fluents"), 8, ":strips");
  std::string e = loadErrors(no_req, kFuelProblem);
  EXPECT_NE(e.find("needs the requirement :numeric-fluents"), std::string::npos) << e;
  const char* conditional = R"(
(define (domain c) (:requirements :fluents :conditional-effects)
  (:predicates (p)) (:functions (x))
  (:action a :parameters () :effect (when (p) (increase (x) 1))))
)";
  std::string e2 =
      loadErrors(conditional, "(define (problem q) (:domain c) (:init (p) (= (x) 0)) (:goal (>= (x) 1)))");
  EXPECT_NE(e2.find("conditional numeric effects are not supported (action 'a')"), std::string::npos) << e2;
  std::string e3 = loadErrors(
      kFuelDomain, std::string(kFuelProblem)
                       .replace(std::string(kFuelProblem).find("(:metric minimize"), 17, "(:metric lower"));
  EXPECT_NE(e3.find("expected (:metric minimize|maximize expression)"), std::string::npos) << e3;
}

// The IPC 2002 numeric track (problems/ipc-numeric): every problem solved by lama and validated —
// but satellite/pfile5, where lama expands 660,055 states (20 s in a release build, more than a
// minute under the sanitizers: fuel consumed makes states that differ only in fuel distinct;
// docs/benchmarks.md). It is solved by ehc here (32 expansions), and by lama in
// `asymov-task bench problems/ipc-numeric --search lama`.
TEST(Numeric, Ipc2002NumericDomainsAreSolvedAndValidated) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(ASYMOV_PROBLEMS_DIR) / "ipc-numeric";
  int solved = 0;
  for (const auto& dir : fs::directory_iterator(root)) {
    if (!dir.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(dir.path())) {
      if (f.path().extension() != ".pddl" || f.path().filename() == "domain.pddl") continue;
      const std::string domain = (dir.path() / "domain.pddl").string();
      Diagnostics d;
      auto t = loadTask(domain, f.path().string(), d);
      ASSERT_TRUE(t.isOk()) << f.path() << "\n" << d.toString();
      const bool slow_for_lama = dir.path().filename() == "satellite" && f.path().filename() == "pfile5.pddl";
      SearchOptions options;
      options.algorithm = slow_for_lama ? SearchOptions::Algorithm::kEhc : SearchOptions::Algorithm::kLama;
      auto result = search(*t, options, Deadline::in(std::chrono::seconds(120)));
      ASSERT_TRUE(result.status.isOk()) << f.path() << ": " << result.status.toString();
      std::vector<std::string> steps;
      for (ActionId a : result.plan)
        if (!(*t)->actions()[static_cast<std::size_t>(a)].internal)
          steps.push_back((*t)->actions()[static_cast<std::size_t>(a)].toString());
      auto v = validatePlan(domain, f.path().string(), steps, d);
      EXPECT_TRUE(v.valid) << f.path() << ": " << v.message;
      ++solved;
    }
  }
  EXPECT_EQ(solved, 30);
}

}  // namespace
}  // namespace asymov::symbolic
