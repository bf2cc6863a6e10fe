// Search engines on small tasks: plans are checked by simulation, statuses for unsolvable tasks,
// deadlines and cancellation, and cost overrides steering the plan.
#include "asymov/symbolic/search.h"

#include <gtest/gtest.h>

#include "test_util.h"

namespace asymov::symbolic {
namespace {

using testing::loadText;
using testing::simulates;
using Algorithm = SearchOptions::Algorithm;

// A grid-like corridor with a shortcut: a-b-c-d-e and a direct a-e edge that costs 10.
const char* kDomain = R"(
(define (domain corridor) (:requirements :typing :action-costs)
  (:types place)
  (:predicates (at ?p - place) (edge ?p ?q - place) (shortcut ?p ?q - place))
  (:functions (total-cost) - number)
  (:action step :parameters (?p ?q - place) :precondition (and (at ?p) (edge ?p ?q))
    :effect (and (at ?q) (not (at ?p)) (increase (total-cost) 1)))
  (:action jump :parameters (?p ?q - place) :precondition (and (at ?p) (shortcut ?p ?q))
    :effect (and (at ?q) (not (at ?p)) (increase (total-cost) 10))))
)";
const char* kProblem = R"(
(define (problem c1) (:domain corridor) (:objects a b c d e - place)
  (:init (at a) (edge a b) (edge b c) (edge c d) (edge d e) (edge b a) (edge c b) (edge d c) (edge e d)
         (shortcut a e) (= (total-cost) 0))
  (:goal (at e)) (:metric minimize (total-cost)))
)";

class SearchAlgorithms : public ::testing::TestWithParam<Algorithm> {};

TEST_P(SearchAlgorithms, FindsAValidPlan) {
  auto t = loadText(kDomain, kProblem);
  ASSERT_NE(t, nullptr);
  SearchOptions o;
  o.algorithm = GetParam();
  auto r = search(t, o, Deadline::in(std::chrono::seconds(10)));
  ASSERT_TRUE(r.status.isOk()) << r.status.toString();
  EXPECT_TRUE(simulates(*t, r.plan));
  EXPECT_DOUBLE_EQ(r.cost, t->planCost(r.plan));
  EXPECT_GT(r.evaluations, 0u);
}

TEST_P(SearchAlgorithms, UnsolvableIsNotFound) {
  auto t = loadText(kDomain, R"((define (problem c2) (:domain corridor) (:objects a b c - place)
      (:init (at a) (edge a b) (edge b a) (edge c b)) (:goal (at c))))");
  ASSERT_NE(t, nullptr);
  SearchOptions o;
  o.algorithm = GetParam();
  auto r = search(t, o, Deadline::in(std::chrono::seconds(10)));
  EXPECT_EQ(r.status.code(), StatusCode::kNotFound) << r.status.toString();
  EXPECT_TRUE(r.plan.empty());
}

TEST_P(SearchAlgorithms, CancelledAndExpiredDeadlines) {
  // 10 switches (1024 states); "press" needs s1 both on and off: relaxed-reachable, really not.
  std::string dom = R"((define (domain sw) (:requirements :typing) (:types s) (:constants s1 - s)
    (:predicates (on ?x - s) (off ?x - s) (lock))
    (:action flip-on :parameters (?x - s) :precondition (off ?x) :effect (and (on ?x) (not (off ?x))))
    (:action flip-off :parameters (?x - s) :precondition (on ?x) :effect (and (off ?x) (not (on ?x))))
    (:action press :parameters () :precondition (and (on s1) (off s1)) :effect (lock))))";
  std::string prob =
      "(define (problem sw1) (:domain sw) (:objects s2 s3 s4 s5 s6 s7 s8 s9 s10 - s) "
      "(:init (off s1) (off s2) (off s3) (off s4) (off s5) (off s6) (off s7) (off s8) (off s9) "
      "(off s10)) (:goal (lock)))";
  auto t = loadText(dom, prob);
  ASSERT_NE(t, nullptr);
  SearchOptions o;
  o.algorithm = GetParam();
  CancelToken token;
  token.cancel();
  auto r = search(t, o, Deadline(Clock::now() + std::chrono::hours(1), token));
  EXPECT_EQ(r.status.code(), StatusCode::kCancelled) << r.status.toString();
  auto r2 = search(t, o, Deadline(Clock::now() - std::chrono::seconds(1)));
  EXPECT_EQ(r2.status.code(), StatusCode::kDeadlineExceeded) << r2.status.toString();
  auto r3 = search(t, o, Deadline::in(std::chrono::seconds(60)));
  EXPECT_EQ(r3.status.code(), StatusCode::kNotFound) << r3.status.toString();
  EXPECT_GE(r3.expansions, 1024u);  // proved by exhausting the reachable states
}

INSTANTIATE_TEST_SUITE_P(All, SearchAlgorithms,
                         ::testing::Values(Algorithm::kEhc, Algorithm::kGbfs, Algorithm::kWAstar,
                                           Algorithm::kLama));

TEST(Search, WeightedAStarWithWeightOneIsCostOptimalHere) {
  auto t = loadText(kDomain, kProblem);
  ASSERT_NE(t, nullptr);
  SearchOptions o;
  o.algorithm = Algorithm::kWAstar;
  o.weight = 1.0;
  auto r = search(t, o, Deadline::never());
  ASSERT_TRUE(r.status.isOk());
  EXPECT_DOUBLE_EQ(r.cost, 4);  // four steps beat the jump (10)
  EXPECT_EQ(r.plan.size(), 4u);
}

TEST(Search, CostOverrideSteersThePlan) {
  auto t = loadText(kDomain, kProblem);
  ASSERT_NE(t, nullptr);
  // Make "step c d" unusable (a geometric failure): the only way is the jump.
  std::vector<double> costs;
  for (const auto& a : t->actions()) costs.push_back(a.cost);
  auto blocked = t->findAction("step", std::vector<std::string>{"c", "d"});
  ASSERT_TRUE(blocked.has_value());
  costs[static_cast<std::size_t>(*blocked)] = kInfinity;
  for (auto alg : {Algorithm::kEhc, Algorithm::kGbfs, Algorithm::kWAstar}) {
    SearchOptions o;
    o.algorithm = alg;
    o.cost_override = costs;
    auto r = search(t, o, Deadline::never());
    ASSERT_TRUE(r.status.isOk());
    ASSERT_EQ(r.plan.size(), 1u);
    EXPECT_EQ(t->actions()[static_cast<std::size_t>(r.plan[0])].toString(), "(jump a e)");
  }
}

TEST(Search, ParseAlgorithm) {
  EXPECT_EQ(*parseAlgorithm("wastar"), Algorithm::kWAstar);
  EXPECT_FALSE(parseAlgorithm("astar!").isOk());
}

}  // namespace
}  // namespace asymov::symbolic
