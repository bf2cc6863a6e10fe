// Hostile but syntactically valid PDDL (issue 17): deep nesting, many variables, grounding that
// would run past the time limit or the size bounds. Each input is generated here; each must give a
// clear error (file:line:col or a status), never a crash.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "grounder.h"
#include "pddl_parser.h"
#include "sexpr.h"
#include "test_util.h"

namespace asymov::symbolic {
namespace {

using testing::loadErrors;

const char* kDomain =
    "(define (domain d)\n(:requirements :adl)\n(:types loc)\n(:predicates (at ?x - loc))\n"
    "(:action move :parameters (?x ?y - loc) :precondition (at ?x) :effect (and (at ?y) (not (at ?x)))))";

std::string repeat(const std::string& s, std::size_t n) {
  std::string out;
  out.reserve(s.size() * n);
  for (std::size_t i = 0; i < n; ++i) out += s;
  return out;
}

// A problem whose goal is `open`^depth (at b) `)`^depth.
std::string problemWithGoal(const std::string& open, std::size_t depth) {
  return "(define (problem p) (:domain d) (:objects a b - loc) (:init (at a))\n(:goal " +
         repeat(open, depth) + "(at b)" + repeat(")", depth) + "))";
}

TEST(ParserErrors, GoalNestedTenThousandNotsIsAnInputError) {
  std::string e = loadErrors(kDomain, problemWithGoal("(not ", 10000));
  // The nots start at line 2, column 8, two levels deep: the 511th "(not " is one level too many.
  const std::string where =
      "problem.pddl:2:" + std::to_string(8 + 5 * static_cast<int>(pddl::kMaxNestingDepth - 2)) + ": ";
  EXPECT_EQ(e, where + "expressions nest deeper than 512 levels (the PDDL reader's limit)\n")
      << e.substr(0, 300);
}

TEST(ParserErrors, GoalNestedTwentyThousandAndsIsAnInputError) {
  std::string e = loadErrors(kDomain, problemWithGoal("(and ", 20000));
  EXPECT_NE(e.find("expressions nest deeper than 512 levels"), std::string::npos) << e.substr(0, 300);
}

TEST(ParserErrors, MillionOpenParenthesesAreAnInputError) {
  // The s-expression destructor recursed over depth: 316,000 parentheses overflowed the stack.
  std::string e = loadErrors(kDomain, repeat("(", 1000000) + repeat(")", 1000000));
  EXPECT_NE(e.find("problem.pddl:1:" + std::to_string(pddl::kMaxNestingDepth + 1) +
                   ": expressions nest deeper than 512 levels"),
            std::string::npos)
      << e.substr(0, 300);
}

TEST(ParserErrors, GoalNestedJustBelowTheLimitLoads) {
  // (define (:goal <nots> ...)): two levels are taken by define and :goal.
  const std::size_t depth = pddl::kMaxNestingDepth - 3;
  EXPECT_EQ(loadErrors(kDomain, problemWithGoal("(not ", depth - (depth % 2))), "");
  EXPECT_EQ(loadErrors(kDomain, problemWithGoal("(and ", depth)), "");
}

TEST(ParserErrors, ActionWithThousandParametersIsAnInputError) {
  std::string params;
  for (int i = 0; i < 1000; ++i) params += " ?v" + std::to_string(i);
  std::string domain =
      "(define (domain d)\n(:requirements :strips)\n(:predicates (at ?x))\n(:action m :parameters (" +
      params + ") :precondition (at ?v0) :effect (at ?v1)))";
  std::string e =
      loadErrors(domain, "(define (problem p) (:domain d) (:objects a) (:init (at a)) (:goal (at a)))");
  EXPECT_NE(e.find("more than 256 variables in action parameters"), std::string::npos) << e.substr(0, 300);
}

TEST(ParserErrors, NestedQuantifiersWithTooManyVariablesInScopeAreAnInputError) {
  // Ten nested foralls of 30 variables each: 300 in scope at the innermost.
  std::string goal = "(at a)", open;
  for (int level = 0; level < 10; ++level) {
    std::string vars;
    for (int i = 0; i < 30; ++i) vars += " ?v" + std::to_string(level) + "_" + std::to_string(i);
    open += "(forall (" + vars + " - loc) ";
    goal += ")";
  }
  std::string e =
      loadErrors(kDomain, "(define (problem p) (:domain d) (:objects a - loc) (:init (at a))\n(:goal " +
                              open + goal + "))");
  EXPECT_NE(e.find("more than 256 variables in scope (the PDDL reader's limit)"), std::string::npos)
      << e.substr(0, 300);
}

TEST(GroundingLimits, QuantifierWithManyVariablesNeedsNoStack) {
  // forall over 200 variables of the one object: 200 nested levels of enumeration, done iteratively.
  std::string vars;
  for (int i = 0; i < 200; ++i) vars += " ?v" + std::to_string(i);
  std::string problem =
      "(define (problem p) (:domain d) (:objects a - loc) (:init (at a))\n(:goal (forall (" + vars +
      " - loc) (or (at a) (at ?v0)))))";
  EXPECT_EQ(loadErrors(kDomain, problem), "");
}

// Six parameters over twelve objects: 3 million bindings, far more than a few milliseconds.
std::string slowDomain() {
  return "(define (domain d)\n(:requirements :strips)\n(:predicates (p ?x) (q ?a ?b ?c ?d ?e ?f))\n"
         "(:action m :parameters (?a ?b ?c ?d ?e ?f) :precondition (and) :effect (q ?a ?b ?c ?d ?e ?f)))";
}
std::string slowProblem() {
  std::string objects;
  for (int i = 0; i < 12; ++i) objects += " o" + std::to_string(i);
  return "(define (problem p) (:domain d) (:objects" + objects + ") (:init (p o0)) (:goal (p o1)))";
}

TEST(GroundingLimits, GroundingStopsAtTheDeadline) {
  Diagnostics d;
  const auto t0 = Clock::now();
  auto task = loadTaskFromText(slowDomain(), "domain.pddl", slowProblem(), "problem.pddl", d,
                               Deadline::in(std::chrono::milliseconds(200)));
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  ASSERT_FALSE(task.isOk());
  EXPECT_EQ(task.status().code(), StatusCode::kDeadlineExceeded) << task.status().toString();
  EXPECT_LT(seconds, 1.2);
  EXPECT_TRUE(d.empty()) << d.toString();
}

TEST(GroundingLimits, CancelledGroundingSaysSo) {
  CancelToken token;
  token.cancel();
  Diagnostics d;
  auto task = loadTaskFromText(slowDomain(), "domain.pddl", slowProblem(), "problem.pddl", d,
                               Deadline(Clock::time_point::max(), token));
  ASSERT_FALSE(task.isOk());
  EXPECT_EQ(task.status().code(), StatusCode::kCancelled) << task.status().toString();
}

TEST(GroundingLimits, GroundActionsBeyondTheBoundAreResourceExhausted) {
  // Past the bound on ground actions: a clear status, not an out-of-memory kill. (The default bound,
  // kMaxGroundActions, takes a minute to reach; the same check with a smaller one.)
  Diagnostics d;
  pddl::Domain domain;
  pddl::Problem problem;
  ASSERT_TRUE(pddl::parseDomain(slowDomain(), "domain.pddl", domain, d)) << d.toString();
  ASSERT_TRUE(pddl::parseProblem(slowProblem(), "problem.pddl", domain, problem, d)) << d.toString();
  GroundTaskData data;
  GroundingLimits limits;
  limits.max_actions = 10000;
  Status status = groundTask(domain, problem, data, d, Deadline::never(), limits);
  EXPECT_EQ(status.code(), StatusCode::kResourceExhausted) << status.toString();
  EXPECT_EQ(status.message(),
            "grounding stopped: more than 10000 ground actions (the grounder's size bound)");
  limits = {};
  limits.max_bindings = 5000;
  status = groundTask(domain, problem, data, d, Deadline::never(), limits);
  EXPECT_EQ(status.code(), StatusCode::kResourceExhausted) << status.toString();
  EXPECT_NE(status.message().find("more than 5000 action parameter bindings"), std::string::npos);
  EXPECT_TRUE(d.empty()) << d.toString();
}

TEST(GroundingLimits, HugeDisjunctiveGoalIsTooLargeToNormalise) {
  // (and (or a b) (or a b) ...) distinct literals: 2^40 clauses, refused at the clause bound.
  std::string goal = "(and";
  for (int i = 0; i < 40; ++i) goal += " (or (at a) (at b" + std::to_string(i) + "))";
  goal += ")";
  std::string objects;
  for (int i = 0; i < 40; ++i) objects += " b" + std::to_string(i);
  std::string problem = "(define (problem p) (:domain d) (:objects a" + objects +
                        " - loc) (:init (at a))\n(:goal " + goal + "))";
  std::string e = loadErrors(kDomain, problem);
  EXPECT_NE(e.find("problem.pddl:2:8: goal is too large to normalise"), std::string::npos) << e;
}

}  // namespace
}  // namespace asymov::symbolic
