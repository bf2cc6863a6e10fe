// Fact landmarks and the landmark-count heuristic on hand-checked tasks, and LAMA's first search on
// generated blocksworld problems larger than the IPC set (where EHC falls into plateaus).
#include "asymov/symbolic/landmarks.h"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "asymov/symbolic/search.h"
#include "test_util.h"

namespace asymov::symbolic {
namespace {

using testing::loadText;
using testing::simulates;

// A key opens a door; the goal is behind the door: (have-key) and (door-open) are landmarks,
// (have-key) ordered before (door-open), (door-open) before (at room2).
const char* kDoorDomain = R"(
(define (domain door) (:requirements :strips)
  (:predicates (at-room1) (at-room2) (at-keyroom) (have-key) (door-open))
  (:action to-keyroom :parameters () :precondition (at-room1) :effect (and (at-keyroom) (not (at-room1))))
  (:action back :parameters () :precondition (at-keyroom) :effect (and (at-room1) (not (at-keyroom))))
  (:action take-key :parameters () :precondition (at-keyroom) :effect (have-key))
  (:action open :parameters () :precondition (and (at-room1) (have-key)) :effect (door-open))
  (:action enter :parameters () :precondition (and (at-room1) (door-open))
    :effect (and (at-room2) (not (at-room1)))))
)";
const char* kDoorProblem = "(define (problem d1) (:domain door) (:init (at-room1)) (:goal (at-room2)))";

std::int32_t landmarkNamed(const GroundTask& t, const LandmarkGraph& g, const std::string& name) {
  for (std::size_t i = 0; i < g.size(); ++i)
    if (t.facts()[static_cast<std::size_t>(g.fact(i))].toString() == name)
      return static_cast<std::int32_t>(i);
  return -1;
}

TEST(Landmarks, BackChainsThroughSharedPreconditions) {
  auto t = loadText(kDoorDomain, kDoorProblem);
  ASSERT_NE(t, nullptr);
  const LandmarkGraph g(*t);
  EXPECT_FALSE(g.unreachableLandmark());
  const auto goal = landmarkNamed(*t, g, "(at-room2)");
  const auto door = landmarkNamed(*t, g, "(door-open)");
  const auto key = landmarkNamed(*t, g, "(have-key)");
  const auto keyroom = landmarkNamed(*t, g, "(at-keyroom)");
  ASSERT_GE(goal, 0);
  ASSERT_GE(door, 0);
  ASSERT_GE(key, 0);
  ASSERT_GE(keyroom, 0);
  EXPECT_TRUE(g.isGoal(static_cast<std::size_t>(goal)));
  EXPECT_FALSE(g.isGoal(static_cast<std::size_t>(door)));
  auto has_parent = [&](std::int32_t child, std::int32_t parent) {
    const auto& p = g.parents(static_cast<std::size_t>(child));
    return std::find(p.begin(), p.end(), parent) != p.end();
  };
  EXPECT_TRUE(has_parent(goal, door));
  EXPECT_TRUE(has_parent(door, key));
  EXPECT_TRUE(has_parent(key, keyroom));
}

TEST(Landmarks, CountFallsAlongAPlanAndCountsLandmarksNeededAgain) {
  auto t = loadText(kDoorDomain, kDoorProblem);
  ASSERT_NE(t, nullptr);
  const LandmarkGraph g(*t);
  const LandmarkCountHeuristic h(*t, g);
  State s = t->initialState();
  LandmarkSet reached = h.initialReached(s);
  // Not yet reached: at-keyroom, have-key, door-open, at-room2.
  EXPECT_DOUBLE_EQ(h.value(s, reached), 4.0);
  auto step = [&](const std::string& name) {
    auto a = t->findAction(name, {});
    ASSERT_TRUE(a.has_value()) << name;
    ASSERT_TRUE(t->isApplicable(s, *a)) << name;
    s = t->successor(s, *a);
    reached = h.reachedAfter(reached, s);
  };
  // at-room1 (initial, needed by open and enter) is false while in the key room: counted again.
  step("to-keyroom");
  EXPECT_DOUBLE_EQ(h.value(s, reached), 4.0);
  step("take-key");
  EXPECT_DOUBLE_EQ(h.value(s, reached), 3.0);
  step("back");
  // at-room1 is true again; at-keyroom, false, is no longer needed (have-key is reached).
  EXPECT_DOUBLE_EQ(h.value(s, reached), 2.0);
  std::vector<ActionId> applicable, preferred;
  t->applicable(s, applicable);
  h.preferredOperators(s, reached, applicable, preferred);
  ASSERT_EQ(preferred.size(), 1u);
  EXPECT_EQ(t->actions()[static_cast<std::size_t>(preferred[0])].name, "open");
  step("open");
  step("enter");
  EXPECT_DOUBLE_EQ(h.value(s, reached), 0.0);
  EXPECT_TRUE(t->isGoal(s));
}

TEST(Landmarks, UnreachableGoalIsDetected) {
  auto t =
      loadText(kDoorDomain, "(define (problem d2) (:domain door) (:init (at-room2)) (:goal (have-key)))");
  ASSERT_NE(t, nullptr);
  EXPECT_TRUE(LandmarkGraph(*t).unreachableLandmark());
  SearchOptions o;
  o.algorithm = SearchOptions::Algorithm::kLama;
  auto r = search(t, o, Deadline::in(std::chrono::seconds(10)));
  EXPECT_EQ(r.status.code(), StatusCode::kNotFound) << r.status.toString();
}

// The 4-operator blocksworld of the IPC, n blocks in random towers (seeded), goal a random tower set.
std::string blocksDomain() {
  return R"((define (domain blocks) (:requirements :strips)
  (:predicates (on ?x ?y) (ontable ?x) (clear ?x) (handempty) (holding ?x))
  (:action pick-up :parameters (?x) :precondition (and (clear ?x) (ontable ?x) (handempty))
    :effect (and (not (ontable ?x)) (not (clear ?x)) (not (handempty)) (holding ?x)))
  (:action put-down :parameters (?x) :precondition (holding ?x)
    :effect (and (not (holding ?x)) (clear ?x) (handempty) (ontable ?x)))
  (:action stack :parameters (?x ?y) :precondition (and (holding ?x) (clear ?y))
    :effect (and (not (holding ?x)) (not (clear ?y)) (clear ?x) (handempty) (on ?x ?y)))
  (:action unstack :parameters (?x ?y) :precondition (and (on ?x ?y) (clear ?x) (handempty))
    :effect (and (holding ?x) (clear ?y) (not (clear ?x)) (not (handempty)) (not (on ?x ?y)))))
)";
}

std::string towers(const std::vector<int>& order, std::mt19937& rng, bool init) {
  std::ostringstream out;
  std::size_t i = 0;
  while (i < order.size()) {
    const std::size_t height = 1 + rng() % 5;
    const std::size_t end = std::min(order.size(), i + height);
    out << (init ? "(ontable b" : "(ontable b") << order[i] << ") ";
    for (std::size_t k = i + 1; k < end; ++k) out << "(on b" << order[k] << " b" << order[k - 1] << ") ";
    if (init) out << "(clear b" << order[end - 1] << ") ";
    i = end;
  }
  return out.str();
}

std::string blocksProblem(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  std::ostringstream p;
  p << "(define (problem bw" << n << ") (:domain blocks) (:objects";
  for (int i = 0; i < n; ++i) p << " b" << i;
  std::shuffle(order.begin(), order.end(), rng);
  p << ") (:init (handempty) " << towers(order, rng, true) << ")";
  std::shuffle(order.begin(), order.end(), rng);
  p << " (:goal (and " << towers(order, rng, false) << ")))";
  return p.str();
}

class LamaBlocks : public ::testing::TestWithParam<int> {};

TEST_P(LamaBlocks, SolvesGeneratedBlocksworld) {
  auto t = loadText(blocksDomain(), blocksProblem(GetParam(), 7));
  ASSERT_NE(t, nullptr);
  SearchOptions o;
  o.algorithm = SearchOptions::Algorithm::kLama;
  auto r = search(t, o, Deadline::in(std::chrono::seconds(300)));
  ASSERT_TRUE(r.status.isOk()) << r.status.toString();
  EXPECT_TRUE(simulates(*t, r.plan));
}

INSTANTIATE_TEST_SUITE_P(Sizes, LamaBlocks, ::testing::Values(25, 35));

}  // namespace
}  // namespace asymov::symbolic
