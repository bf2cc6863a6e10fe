// Grounding: static facts split off, reachability pruning, typing, equality, quantifiers and
// disjunctions compiled away, conditional effects, disjunctive goals.
#include <gtest/gtest.h>

#include <algorithm>

#include "test_util.h"

namespace asymov::symbolic {
namespace {

using testing::loadText;

// A hybrid-style domain: robots move along static connections of a roadmap type.
const char* kRoadmapDomain = R"(
(define (domain roadmap)
  (:requirements :typing :negative-preconditions :equality)
  (:types robot position roadmap-type - object)
  (:predicates (at ?r - robot ?p - position) (connection ?p ?q - position)
               (belongs-to ?p - position ?t - roadmap-type) (busy ?p - position))
  (:action goto
    :parameters (?r - robot ?p ?q - position ?t - roadmap-type)
    :precondition (and (at ?r ?p) (connection ?p ?q) (belongs-to ?q ?t) (not (= ?p ?q)) (not (busy ?q)))
    :effect (and (at ?r ?q) (not (at ?r ?p)) (busy ?q) (not (busy ?p)))))
)";
const char* kRoadmapProblem = R"(
(define (problem p1) (:domain roadmap)
  (:objects r1 - robot a b c d - position ti - roadmap-type)
  (:init (at r1 a) (busy a) (connection a b) (connection b c) (connection c c) (connection b a)
         (belongs-to a ti) (belongs-to b ti) (belongs-to c ti) (belongs-to d ti))
  (:goal (at r1 c)))
)";

TEST(Grounding, StaticFactsAreSplitOffAndKept) {
  auto t = loadText(kRoadmapDomain, kRoadmapProblem);
  ASSERT_NE(t, nullptr);
  // connection and belongs-to never change: static; 4 connection + 4 belongs-to.
  EXPECT_EQ(t->staticFacts().size(), 8u);
  EXPECT_TRUE(t->isStaticFact("connection", std::vector<std::string>{"a", "b"}));
  EXPECT_FALSE(t->findFact("connection", std::vector<std::string>{"a", "b"}).has_value());
  for (const auto& f : t->facts()) EXPECT_TRUE(f.predicate == "at" || f.predicate == "busy") << f.toString();
}

TEST(Grounding, ReachabilityPrunesAndEqualityFilters) {
  auto t = loadText(kRoadmapDomain, kRoadmapProblem);
  ASSERT_NE(t, nullptr);
  // Reachable moves: a->b, b->c, b->a (c->c excluded by equality; d never reached).
  std::vector<std::string> names;
  for (const auto& a : t->actions()) names.push_back(a.toString());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"(goto r1 a b ti)", "(goto r1 b a ti)", "(goto r1 b c ti)"}));
  EXPECT_FALSE(t->findFact("at", std::vector<std::string>{"r1", "d"}).has_value());
  // Static preconditions relied upon are recorded.
  auto id = t->findAction("goto", std::vector<std::string>{"r1", "a", "b", "ti"});
  ASSERT_TRUE(id.has_value());
  const auto& act = t->actions()[static_cast<std::size_t>(*id)];
  std::vector<std::string> statics;
  for (auto s : act.static_pre) statics.push_back(t->staticFacts()[static_cast<std::size_t>(s)].toString());
  std::sort(statics.begin(), statics.end());
  EXPECT_EQ(statics, (std::vector<std::string>{"(belongs-to b ti)", "(connection a b)"}));
  EXPECT_EQ(act.neg_pre.size(), 1u);  // (not (busy b))
  EXPECT_EQ(t->facts()[static_cast<std::size_t>(act.neg_pre[0])].toString(), "(busy b)");
}

TEST(Grounding, ObjectTypesAndStateSize) {
  auto t = loadText(kRoadmapDomain, kRoadmapProblem);
  ASSERT_NE(t, nullptr);
  EXPECT_TRUE(t->objectIsOfType("r1", "robot"));
  EXPECT_TRUE(t->objectIsOfType("a", "object"));
  EXPECT_FALSE(t->objectIsOfType("a", "robot"));
  EXPECT_EQ(t->bytesPerState(), 8u);
  EXPECT_EQ(t->actionsTouching("connection").size(), 3u);
  EXPECT_FALSE(t->isGoal(t->initialState()));
}

TEST(Grounding, QuantifiersAndDisjunctionsAreCompiledAway) {
  const char* dom = R"(
(define (domain q) (:requirements :adl)
  (:types item)
  (:predicates (ready ?i - item) (done) (special ?i - item) (open))
  (:action finish :parameters ()
    :precondition (forall (?i - item) (or (ready ?i) (special ?i)))
    :effect (done))
  (:action prepare :parameters (?i - item) :precondition (exists (?j - item) (and (special ?j) (not (= ?i ?j))))
    :effect (ready ?i))
  (:action unlock :parameters () :precondition (imply (open) (done)) :effect (open))))";
  const char* prob = R"((define (problem q1) (:domain q) (:objects i1 i2 i3 - item)
    (:init (special i3)) (:goal (and (done) (open)))))";
  auto t = loadText(dom, prob);
  ASSERT_NE(t, nullptr);
  // prepare i1, i2 (exists j=i3 != i); prepare i3 needs j != i3 special: none.
  int prepares = 0, finishes = 0;
  for (const auto& a : t->actions()) {
    prepares += a.name == "prepare";
    finishes += a.name == "finish";
  }
  EXPECT_EQ(prepares, 2);
  EXPECT_EQ(finishes, 1);  // one disjunct: (ready i1) (ready i2), i3 special statically
  auto fin = t->findAction("finish", std::vector<std::string>{});
  ASSERT_TRUE(fin.has_value());
  EXPECT_EQ(t->actions()[static_cast<std::size_t>(*fin)].pre.size(), 2u);
  // unlock: (imply open done) = (or (not open) done) -> two ground actions.
  int unlocks = 0;
  for (const auto& a : t->actions()) unlocks += a.name == "unlock";
  EXPECT_EQ(unlocks, 2);
}

TEST(Grounding, ConditionalEffectsInSuccessor) {
  // Briefcase: moving the case moves what is inside, and only that.
  const char* dom = R"(
(define (domain briefcase) (:requirements :typing :conditional-effects :negative-preconditions)
  (:types portable location)
  (:predicates (at ?y - portable ?x - location) (in ?x - portable) (is-at ?x - location))
  (:action move :parameters (?m ?l - location) :precondition (is-at ?m)
    :effect (and (is-at ?l) (not (is-at ?m))
                 (forall (?x - portable) (when (in ?x) (and (at ?x ?l) (not (at ?x ?m)))))))
  (:action put-in :parameters (?x - portable ?l - location)
    :precondition (and (not (in ?x)) (at ?x ?l) (is-at ?l)) :effect (in ?x))))";
  const char* prob = R"((define (problem b1) (:domain briefcase)
    (:objects home office - location p q - portable)
    (:init (at p home) (at q home) (is-at home)) (:goal (and (at p office) (at q home)))))";
  auto t = loadText(dom, prob);
  ASSERT_NE(t, nullptr);
  auto put = t->findAction("put-in", std::vector<std::string>{"p", "home"});
  auto move = t->findAction("move", std::vector<std::string>{"home", "office"});
  ASSERT_TRUE(put && move);
  EXPECT_FALSE(t->actions()[static_cast<std::size_t>(*move)].cond.empty());
  State s = t->successor(t->initialState(), *put);
  s = t->successor(s, *move);
  auto fact = [&](const char* p, std::vector<std::string> args) { return *t->findFact(p, args); };
  EXPECT_TRUE(s.test(fact("at", {"p", "office"})));
  EXPECT_FALSE(s.test(fact("at", {"p", "home"})));
  EXPECT_TRUE(s.test(fact("at", {"q", "home"})));
  EXPECT_TRUE(t->isGoal(s));
  std::vector<ActionId> app;
  t->applicable(s, app);
  for (ActionId a : app) EXPECT_TRUE(t->isApplicable(s, a));
}

TEST(Grounding, DisjunctiveGoalGetsInternalGoalActions) {
  const char* dom = R"((define (domain g) (:requirements :adl) (:predicates (a) (b))
    (:action ma :parameters () :effect (a)) (:action mb :parameters () :effect (b))))";
  auto t = loadText(dom, "(define (problem g1) (:domain g) (:init) (:goal (or (a) (b))))");
  ASSERT_NE(t, nullptr);
  int internal = 0;
  for (const auto& a : t->actions()) internal += a.internal;
  EXPECT_EQ(internal, 2);
}

TEST(Grounding, EitherTypesConstantsAndHierarchy) {
  const char* dom = R"(
(define (domain h) (:requirements :typing :equality)
  (:types vehicle - object truck plane - vehicle place)
  (:constants depot - place)
  (:predicates (at ?v - vehicle ?p - place) (visited ?x - (either vehicle place)))
  (:action go :parameters (?v - vehicle ?p - place) :precondition (not (= ?p depot))
    :effect (and (at ?v ?p) (visited ?v) (visited ?p))))
)";
  const char* prob = R"((define (problem h1) (:domain h) (:objects t1 - truck p1 - plane x - place)
    (:init (at t1 depot)) (:goal (and (visited x) (visited p1)))))";
  auto t = loadText(dom, prob);
  ASSERT_NE(t, nullptr);
  // go: vehicles {t1, p1} x places {x} (depot excluded by equality with the constant).
  EXPECT_EQ(t->numActions(), 2u);
  EXPECT_TRUE(t->objectIsOfType("t1", "vehicle"));
  EXPECT_TRUE(t->objectIsOfType("depot", "place"));
  EXPECT_EQ(t->objectTypes(0).front(), "place");  // constants come first
  EXPECT_TRUE(t->findFact("visited", std::vector<std::string>{"x"}).has_value());
}

TEST(Grounding, ApplicableMatchesScan) {
  auto t = loadText(kRoadmapDomain, kRoadmapProblem);
  ASSERT_NE(t, nullptr);
  State s = t->initialState();
  for (int step = 0; step < 3; ++step) {
    std::vector<ActionId> app, scan;
    t->applicable(s, app);
    for (ActionId a = 0; a < static_cast<ActionId>(t->numActions()); ++a)
      if (t->isApplicable(s, a)) scan.push_back(a);
    std::sort(app.begin(), app.end());
    EXPECT_EQ(app, scan);
    if (app.empty()) break;
    s = t->successor(s, app.back());
  }
}

}  // namespace
}  // namespace asymov::symbolic
