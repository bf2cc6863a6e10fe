// One test per kind of input error: the message text, file:line:col, and all errors reported at once.
#include <gtest/gtest.h>

#include "test_util.h"

namespace asymov::symbolic {
namespace {

using testing::loadErrors;

const char* kProblem =
    R"((define (problem p) (:domain d) (:objects a b - loc) (:init (at a)) (:goal (at b))))";

std::string domainWith(const std::string& body, const std::string& reqs = ":strips :typing") {
  return "(define (domain d)\n(:requirements " + reqs +
         ")\n(:types loc)\n(:predicates (at ?x - loc) (link ?x ?y - loc))\n" + body + ")";
}

const char* kMove =
    "(:action move :parameters (?x ?y - loc) :precondition (at ?x) :effect (and (at ?y) (not (at ?x))))";

TEST(ParserErrors, ValidInputHasNoErrors) { EXPECT_EQ(loadErrors(domainWith(kMove), kProblem), ""); }

TEST(ParserErrors, UnclosedParenthesisNamesItsPosition) {
  std::string e = loadErrors("(define (domain d)\n  (:predicates (at ?x)\n", kProblem);
  EXPECT_NE(e.find("domain.pddl:2:3: unbalanced parentheses: '(' is never closed"), std::string::npos) << e;
}

TEST(ParserErrors, ExtraClosingParenthesis) {
  std::string e = loadErrors(domainWith(kMove) + ")", kProblem);
  EXPECT_NE(e.find("unbalanced parentheses: unexpected ')'"), std::string::npos) << e;
}

TEST(ParserErrors, UndefinedPredicate) {
  std::string e = loadErrors(
      domainWith("(:action m :parameters (?x - loc) :precondition (att ?x) :effect (at ?x))"), kProblem);
  EXPECT_NE(e.find("domain.pddl:5:50: undefined predicate 'att'"), std::string::npos) << e;
}

TEST(ParserErrors, WrongArity) {
  std::string e = loadErrors(
      domainWith("(:action m :parameters (?x - loc) :precondition (at ?x ?x) :effect (at ?x))"), kProblem);
  EXPECT_NE(e.find("wrong arity for predicate 'at': expected 1 arguments, got 2"), std::string::npos) << e;
}

TEST(ParserErrors, UndefinedTypeVariableAndConstant) {
  std::string e = loadErrors(
      domainWith("(:action m :parameters (?x - place) :precondition (at ?z) :effect (at c1))"), kProblem);
  EXPECT_NE(e.find("undefined type 'place'"), std::string::npos) << e;
  EXPECT_NE(e.find("undefined variable ?z"), std::string::npos) << e;
  EXPECT_NE(e.find("undefined object or constant 'c1'"), std::string::npos) << e;
}

TEST(ParserErrors, TypeMismatchOnObject) {
  std::string dom =
      "(define (domain d) (:requirements :typing) (:types loc robot)\n"
      "(:predicates (at ?r - robot ?l - loc))\n"
      "(:action m :parameters (?r - robot ?l - loc) :effect (at ?r ?l)))";
  std::string prob =
      "(define (problem p) (:domain d) (:objects a - loc r - robot)\n(:init (at a r)) (:goal (at r a)))";
  std::string e = loadErrors(dom, prob);
  EXPECT_NE(e.find("problem.pddl:2:12: type mismatch: argument 1 of 'at' must be of type robot, but 'a' is "
                   "of type loc"),
            std::string::npos)
      << e;
}

TEST(ParserErrors, DuplicateNames) {
  std::string e = loadErrors(domainWith(std::string(kMove) + kMove), kProblem);
  EXPECT_NE(e.find("duplicate action 'move'"), std::string::npos) << e;
  std::string e2 = loadErrors(
      domainWith(kMove), "(define (problem p) (:domain d) (:objects a b a - loc) (:init) (:goal (at b)))");
  EXPECT_NE(e2.find("problem.pddl:1:47: duplicate object 'a'"), std::string::npos) << e2;
  std::string e3 = loadErrors(
      domainWith("(:action m :parameters (?x ?x - loc) :precondition (at ?x) :effect (at ?x))"), kProblem);
  EXPECT_NE(e3.find("duplicate parameter '?x'"), std::string::npos) << e3;
}

TEST(ParserErrors, UnsupportedRequirementsAreRefusedByName) {
  std::string e = loadErrors(domainWith(kMove, ":strips :durative-actions"), kProblem);
  EXPECT_NE(e.find("domain.pddl:2:24: unsupported requirement :durative-actions"), std::string::npos) << e;
  std::string e2 = loadErrors(domainWith(std::string(kMove) + "(:derived (at ?x - loc) (at ?x))"), kProblem);
  EXPECT_NE(e2.find("unsupported requirement :derived-predicates"), std::string::npos) << e2;
  std::string e3 = loadErrors(domainWith(kMove, ":strips :frobnicate"), kProblem);
  EXPECT_NE(e3.find("unknown requirement :frobnicate"), std::string::npos) << e3;
  std::string e4 = loadErrors(
      domainWith("(:action m :parameters (?x - loc) :effect (and (at ?x) (decrease (total-cost) 1)))"),
      kProblem);
  EXPECT_NE(e4.find("'decrease' effect needs the requirement :numeric-fluents"), std::string::npos) << e4;
}

TEST(ParserErrors, ProblemForAnotherDomain) {
  std::string e = loadErrors(
      domainWith(kMove), "(define (problem p) (:domain other) (:objects a - loc) (:init) (:goal (at a)))");
  EXPECT_NE(e.find("problem is for domain 'other' but the domain file defines 'd'"), std::string::npos) << e;
}

TEST(ParserErrors, AllErrorsOfAFileAreReportedAtOnce) {
  std::string e =
      loadErrors(domainWith("(:action m :parameters (?x - loc) :precondition (foo ?x) :effect (bar ?x))\n"
                            "(:action n :parameters (?x - loc) :precondition (at ?x ?x) :effect (at ?q))"),
                 kProblem);
  EXPECT_NE(e.find("domain.pddl:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("domain.pddl:6:"), std::string::npos) << e;
  EXPECT_NE(e.find("undefined predicate 'foo'"), std::string::npos) << e;
  EXPECT_NE(e.find("undefined predicate 'bar'"), std::string::npos) << e;
  EXPECT_NE(e.find("wrong arity"), std::string::npos) << e;
  EXPECT_NE(e.find("undefined variable ?q"), std::string::npos) << e;
}

TEST(ParserErrors, ActionCostWithoutValue) {
  std::string dom =
      "(define (domain d) (:requirements :typing :action-costs) (:types loc)\n"
      "(:predicates (at ?x - loc)) (:functions (total-cost) - number (dist ?a ?b - loc) - number)\n"
      "(:action move :parameters (?x ?y - loc) :precondition (at ?x)\n"
      " :effect (and (at ?y) (not (at ?x)) (increase (total-cost) (dist ?x ?y)))))";
  std::string e = loadErrors(dom,
                             "(define (problem p) (:domain d) (:objects a b - loc) (:init (at a) "
                             "(= (dist a b) 3)) (:goal (at b)))");
  EXPECT_NE(e.find("action 'move' (domain.pddl:3) has cost (dist a a) which has no value in :init"),
            std::string::npos)
      << e;
}

TEST(ParserErrors, MissingFileIsAnError) {
  Diagnostics d;
  auto t = loadTask("/nonexistent/domain.pddl", "/nonexistent/p.pddl", d);
  EXPECT_FALSE(t.isOk());
  EXPECT_NE(d.toString().find("/nonexistent/domain.pddl: cannot open file"), std::string::npos)
      << d.toString();
}

TEST(ParserErrors, NamesAreCaseInsensitive) {
  std::string dom =
      "(DEFINE (DOMAIN D) (:REQUIREMENTS :STRIPS :TYPING) (:TYPES Loc) (:PREDICATES (At ?X - LOC))"
      "(:ACTION Move :PARAMETERS (?x ?y - loc) :PRECONDITION (AT ?x) :EFFECT (and (at ?Y) (NOT (at ?X)))))";
  auto t = testing::loadText(
      dom, "(define (problem p) (:domain d) (:objects A B - loc) (:init (at a)) (:goal (AT b)))");
  ASSERT_NE(t, nullptr);
  std::vector<std::string> args{"B"};
  EXPECT_TRUE(t->findFact("AT", args).has_value());
  EXPECT_TRUE(t->findAction("move", std::vector<std::string>{"a", "b"}).has_value());
}

}  // namespace
}  // namespace asymov::symbolic
