// Fact landmarks of a ground task and the landmark-count heuristic (LAMA: Richter & Westphal 2010,
// "The LAMA planner: guiding cost-based anytime planning with landmarks", JAIR 39; landmark
// generation by back-chaining over first achievers as in Richter, Helmert & Westphal 2008,
// "Landmarks revisited", AAAI, without the domain-transition-graph and disjunctive parts).
//
// A landmark is a fact that every plan makes true at some point. Goals are landmarks; for a
// landmark l not true initially, the *first achievers* of l are the actions that add l and are
// relaxed-reachable without making l true first; a precondition shared by all of them is a landmark
// too, ordered greedy-necessarily before l. The landmark-count heuristic of a state counts the
// landmarks not yet reached on the path to it plus the reached ones that are needed again (goals
// false now, or greedy-necessary parents of an unreached landmark false now). It is path-dependent:
// the search keeps each state's set of reached landmarks (LandmarkSet).
#pragma once

#include <cstdint>
#include <vector>

#include "asymov/symbolic/state.h"
#include "asymov/symbolic/task.h"

namespace asymov::symbolic {

class LandmarkGraph {
 public:
  // Finds the fact landmarks of `task` (goal facts and their back-chained shared preconditions).
  explicit LandmarkGraph(const GroundTask& task);

  std::size_t size() const { return facts_.size(); }
  FactId fact(std::size_t i) const { return facts_[i]; }
  // Landmarks that must be true right before landmark i first becomes true (greedy-necessary).
  const std::vector<std::int32_t>& parents(std::size_t i) const { return parents_[i]; }
  bool isGoal(std::size_t i) const { return is_goal_[i]; }
  // Landmark id of fact f, or -1.
  std::int32_t landmarkOf(FactId f) const { return landmark_of_[static_cast<std::size_t>(f)]; }
  // True when a landmark is unreachable even in the relaxation (the task is unsolvable).
  bool unreachableLandmark() const { return unreachable_; }
  std::size_t numOrderings() const;

 private:
  std::vector<FactId> facts_;
  std::vector<std::vector<std::int32_t>> parents_;
  std::vector<std::uint8_t> is_goal_;
  std::vector<std::int32_t> landmark_of_;
  bool unreachable_ = false;
};

// The landmarks reached on the path to a state: one bit per landmark.
using LandmarkSet = std::vector<std::uint64_t>;

class LandmarkCountHeuristic {
 public:
  LandmarkCountHeuristic(const GroundTask& task, const LandmarkGraph& graph);

  // Reached set of the initial state: the landmarks true in it.
  LandmarkSet initialReached(const State& initial) const;
  // Reached set of `state`, reached from a state whose set was `parent`: also every landmark true
  // in `state` whose greedy-necessary parents were all reached before.
  LandmarkSet reachedAfter(const LandmarkSet& parent, const State& state) const;
  // Landmarks still to reach plus reached landmarks needed again.
  double value(const State& state, const LandmarkSet& reached) const;
  // Preferred operators: of `applicable`, those that add an unreached landmark all of whose parents
  // are reached (the landmarks the search can take next).
  void preferredOperators(const State& state, const LandmarkSet& reached,
                          const std::vector<ActionId>& applicable, std::vector<ActionId>& out) const;
  std::size_t words() const { return words_; }

 private:
  static bool test(const LandmarkSet& s, std::size_t i) { return (s[i >> 6] >> (i & 63)) & 1U; }
  static void set(LandmarkSet& s, std::size_t i) { s[i >> 6] |= std::uint64_t{1} << (i & 63); }
  bool parentsReached(const LandmarkSet& reached, std::size_t i) const;

  const GroundTask& task_;
  const LandmarkGraph& graph_;
  std::size_t words_;
  std::vector<std::vector<std::int32_t>> children_;  // landmark -> landmarks it must precede
};

}  // namespace asymov::symbolic
