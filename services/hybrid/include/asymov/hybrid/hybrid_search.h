// HybridSearch: aSyMov's forward state-space search (§2.3, §3, §4). A state is symbolic facts +
// geometric positions + a LIST of valid geometric states. Close to hill climbing: the most promising
// successor (FF relaxed-plan heuristic, paths assumed valid) is validated geometrically first, and
// when it fails the search backtracks to the best candidate of the whole frontier. Before giving up
// on an action it back-propagates: earlier motions are re-instantiated with other elements of their
// accessibility lists, without changing the symbolic plan, and impossible combinations are recorded.
// Learning actions grow the roadmaps when their estimated cost beats searching on; the heuristic is
// dynamic (actions that failed geometrically cost more until the roadmaps grow).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/hybrid/action_validator.h"
#include "asymov/hybrid/heuristic_service.h"
#include "asymov/hybrid/world_model.h"
#include "asymov/symbolic/heuristic.h"

namespace asymov::hybrid {

struct SearchSettings {
  bool back_propagation = true;
  bool learning = true;
  bool least_commitment = true;
  bool blocker_hint = true;       // beyond the paper: prefer moving what blocked a failed motion
  bool distance_tiebreak = true;  // beyond the paper: break ties by the motion's distance estimate
  bool blocker_subgoals = true;   // beyond the paper: moving an object that blocked a motion is a subgoal
  // FF's helpful actions (beyond the paper): where a state has many successors, only those through
  // helpful actions (and moves of blockers) are evaluated at once; the others wait in the frontier,
  // evaluated when picked.
  bool helpful_actions = true;
  int max_geometric_states = 12;  // per hybrid state
  int backprop_depth = 12;        // how many earlier actions may be re-instantiated
  int backprop_budget = 60;       // validations per back-propagation
  int learning_nodes = 100;       // nodes added by one learning action
  int max_learning_actions = 40;
  double learning_cost = 2.0;    // estimated cost (in heuristic units) of one learning action
  int plateau_expansions = 300;  // expansions without a better h after which learning beats searching on
  double failure_penalty = 2.0;  // dynamic heuristic: extra cost per geometric failure
  // Priority of a candidate: depth_weight x depth + h (+ penalties and hints). 0 = greedy on h, the
  // paper's search close to hill climbing; the improvement phase (PlanningRequest::improve) runs
  // weighted-A* restarts (depth_weight 1 and h weighted down) with max_depth below the best plan.
  double depth_weight = 0;
  double h_weight = 1;
  int max_depth = 0;                 // successors deeper than this are not generated (0: no bound)
  std::uint64_t max_expansions = 0;  // stop (DEADLINE_EXCEEDED) after this many expansions (0: none)
  // When not empty, only these robots act: the motions, grasps and put-downs of every other robot
  // (alone or composed) are not used, and those robots stay where they are (the pipeline's
  // robot portfolio, hybrid/robot_portfolio.h).
  std::vector<std::string> only_robots;
  bool trace = false;  // print every validation on stderr
  // Threads of the in-process heuristic: the FF values of an expansion's successors (and of a
  // frontier refresh) are computed in parallel; the values, hence the plan, are the same for any
  // number. Not used with a task worker.
  int threads = 1;
  // Where the FF values come from (null: in this process; a task worker: coordinator/remote_heuristic.h).
  std::shared_ptr<HeuristicService> heuristic;
};

// One step of the solution: the ground action and the geometric state after it.
struct SolutionStep {
  symbolic::ActionId action;
  GeometricState after;
};

struct SearchStats {
  std::uint64_t expansions = 0, generated = 0, evaluations = 0, validations = 0;
  std::uint64_t geometric_failures = 0, back_propagations = 0, backprop_successes = 0;
  std::uint64_t learning_actions = 0, nogoods = 0;
  std::uint64_t dangling_goals = 0;  // goal plans rejected: an approach with no grasp after it, unrepairable
  std::uint64_t repaired_approaches = 0;   // goal plans whose approaches were repaired
  std::uint64_t regrasped_approaches = 0;  // of them, approaches justified by a re-placement at the end
  std::uint64_t corridor_searches = 0;     // minimum-removal lattice searches of blocked motions
  std::uint64_t deferred = 0;              // successors not evaluated when generated (not helpful)
  std::uint64_t pruned_forks_under = 0;    // motions not generated: the robot's forks are under an object
  std::uint64_t relay_backprops = 0;       // back-propagations that put an object down again where the
                                           // robot about to take it can grasp it (and succeeded)
  std::size_t roadmap_nodes = 0;
  std::size_t roadmaps = 0;  // distinct roadmaps (composed robots of identical geometry share one)
  double seconds = 0;
  double best_h = 0;
};

struct SearchOutcome {
  // OK; NOT_FOUND (symbolically unsolvable); FAILED_PRECONDITION (geometric validation failed
  // everywhere); DEADLINE_EXCEEDED / CANCELLED.
  Status status;
  GeometricState initial;
  std::vector<SolutionStep> steps;
  SearchStats stats;
};

// Progress callback (called about every 0.5 s).
using ProgressFn = std::function<void(const SearchStats&, std::size_t frontier)>;

SearchOutcome hybridSearch(WorldModel& model, const SearchSettings& settings, const Deadline& deadline,
                           const ProgressFn& progress = {});

// The same search, run in slices: several can take turns on one WorldModel (the roadmaps that one
// grows serve the others). Slices are counted in expansions or validations (the geometric work: a
// search whose candidates keep failing validates without expanding), not seconds, so a schedule of
// turns gives the same plan on any machine.
class HybridSearch {
 public:
  HybridSearch(WorldModel& model, const SearchSettings& settings, const Deadline& deadline,
               const ProgressFn& progress = {});
  ~HybridSearch();
  HybridSearch(const HybridSearch&) = delete;
  HybridSearch& operator=(const HybridSearch&) = delete;

  // Runs until the search ends (its outcome, also on later calls), or `expansions` more expansions
  // or `validations` more validations were made (nullopt: paused; 0 = no bound).
  std::optional<SearchOutcome> run(std::uint64_t expansions, std::uint64_t validations = 0);
  bool done() const;
  const SearchStats& stats() const;  // so far

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// CANCELLED or DEADLINE_EXCEEDED ("time limit reached"): how a search ended by `deadline` says so.
Status deadlineStatus(const Deadline& deadline);

}  // namespace asymov::hybrid
