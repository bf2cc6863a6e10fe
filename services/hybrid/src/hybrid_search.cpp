// HybridSearch: forward search over hybrid states with back-propagation and learning actions.
#include "asymov/hybrid/hybrid_search.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_map>

#include "asymov/hybrid/plan_shortening.h"
#include "frontier.h"

namespace asymov::hybrid {

namespace {

using symbolic::ActionId;

struct Node {
  symbolic::State sym;
  int parent = -1;
  ActionId action = -1;
  int depth = 0;
  double h = 0;
  std::vector<GeometricState> geo;
};

using internal::Candidate;
using internal::Frontier;
using internal::kDeferred;

std::string blockerList(const ValidationFailure& f) {
  std::string out;
  for (const auto& b : f.blockers) out += (out.empty() ? " blockers: " : ", ") + b;
  return out;
}

struct Failure {
  Candidate candidate;
  std::string roadmap_body;  // learning on this roadmap may help
};

class Search {
 public:
  Search(WorldModel& model, const SearchSettings& settings, const Deadline& deadline,
         const ProgressFn& progress)
      : model_(model),
        task_(model.task()),
        settings_(settings),
        deadline_(deadline),
        progress_(progress),
        meanings_(classifyActions(model.task(), model.binding())),
        validator_(model, meanings_),
        heuristic_(settings.heuristic ? settings.heuristic
                                      : makeLocalHeuristic(model.task(), static_cast<std::size_t>(
                                                                             std::max(1, settings.threads)))),
        penalties_(model.task().numActions(), 0.0),
        costs_(model.task().numActions(), 0.0),
        hint_(model.task().numActions(), 0.0),
        hint_epoch_(model.task().numActions(), 0) {
    validator_.setLeastCommitment(settings.least_commitment);
    if (settings.blocker_subgoals) validator_.setCorridorsToKeepClear(&corridors_);
    // Motions to positions that only a grasp or an ungrasp reaches, or of bodies that cannot move
    // by themselves, have no geometric meaning: neither searched nor used by the heuristic.
    usable_.assign(meanings_.size(), true);
    for (std::size_t i = 0; i < meanings_.size(); ++i) {
      const ActionMeaning& m = meanings_[i];
      if (m.kind == ActionMeaning::Kind::kUnsupported) usable_[i] = false;
      if (m.kind != ActionMeaning::Kind::kMotion) continue;
      const PositionMeaning* to = model.binding().position(m.to);
      const SymbolicBody* body = model.binding().body(m.body);
      if (to == nullptr || body == nullptr || body->kind == SymbolicBody::Kind::kObject ||
          to->kind == PositionKind::kAfterRelease || to->kind == PositionKind::kAfterGrasp ||
          to->kind == PositionKind::kPlaced) {
        usable_[i] = false;
      }
    }
    if (!settings.only_robots.empty()) {
      // Only these robots act: the motions of every other body that moves by itself (alone or
      // composed), and the grasps and put-downs of the other robots, are not used.
      auto acting = [&](const std::string& name) {
        const SymbolicBody* b = model.binding().body(name);
        const std::string& robot = b == nullptr ? name : b->robot;
        return std::find(settings.only_robots.begin(), settings.only_robots.end(), robot) !=
               settings.only_robots.end();
      };
      for (std::size_t i = 0; i < meanings_.size(); ++i) {
        const ActionMeaning& m = meanings_[i];
        if ((m.kind == ActionMeaning::Kind::kMotion && !acting(m.body)) ||
            ((m.kind == ActionMeaning::Kind::kCompose || m.kind == ActionMeaning::Kind::kDecompose) &&
             !acting(m.robot)))
          usable_[i] = false;
      }
    }
    for (std::size_t i = 0; i < usable_.size(); ++i) {
      if (!usable_[i]) penalties_[i] = symbolic::kInfinity;
    }
    syncCosts();
    // Objects the goal is about (their motions make blockers subgoals).
    for (auto f : model.task().goalFacts()) {
      for (const auto& a : model.task().facts()[static_cast<std::size_t>(f)].args) goal_objects_.insert(a);
    }
    relevant_ = goal_objects_;
    // `on` facts of every object (blocker subgoals).
    const auto& facts = model.task().facts();
    for (std::size_t f = 0; f < facts.size(); ++f) {
      if (facts[f].predicate != "on" || facts[f].args.empty()) continue;
      const SymbolicBody* b = model.binding().body(facts[f].args[0]);
      if (b != nullptr && b->kind == SymbolicBody::Kind::kObject)
        on_facts_[facts[f].args[0]].push_back(static_cast<symbolic::FactId>(f));
    }
  }

  // Runs until the search ends, or `expansions` more expansions or `validations` more validations
  // were made (0: no bound); nullopt when paused (run again to go on).
  std::optional<SearchOutcome> run(std::uint64_t expansions, std::uint64_t validations = 0);
  const SearchStats& stats() const { return stats_; }
  bool ended() const { return outcome_.has_value(); }

 private:
  // Sets up the root; true when the search already ended (outcome_ says how).
  bool start();
  SearchOutcome finish(int goal_node, int goal_geo);
  // The subgoal facts asked with a state's evaluation: door facts [0, door_facts), then one group
  // [begin, end) per blocking object (the cheapest of a group counts).
  struct SubgoalQuery {
    std::vector<symbolic::FactId> facts;
    std::size_t door_facts = 0;
    std::vector<std::pair<std::size_t, std::size_t>> groups;
  };
  SubgoalQuery subgoalsOf(const symbolic::State& s) const;
  template <typename CostOf>
  static double withSubgoals(double h, const SubgoalQuery& q, const CostOf& cost_of);
  double evaluate(const symbolic::State& s, std::vector<ActionId>* helpful = nullptr);
  // evaluate() of every state, in one call to the heuristic service.
  void evaluateBatch(std::span<const symbolic::State> states, std::vector<double>& out);
  // The heuristic changed (roadmaps grew, new subgoals): re-evaluates the frontier (lazily when large).
  void refreshFrontier();
  static constexpr std::size_t kEagerRefreshLimit = 4000;  // candidates
  // costs_ = action cost + penalty, for every action (kept in step with penalties_).
  void syncCosts();
  void generate(int node_id);
  double priority(const Candidate& c) const;
  // Validates `action` from node over its geometric states; the first success wins (lazy).
  std::vector<GeometricState> tryAction(int node_id, ActionId action, ValidationFailure* failure);
  bool backPropagate(int node_id, ActionId action, const ValidationFailure& failure,
                     std::vector<GeometricState>& out);
  // depth_weight x depth + h_weight x h: the part of a candidate's priority that the settings weigh.
  double weighted(const Candidate& c) const;
  bool learningWorthIt(double best_priority) const;
  void learn();
  std::uint64_t nogoodKey(int node_id, ActionId action, const GeometricState& gs) const;
  void noteFailure(const Candidate& c, const ValidationFailure& failure);
  bool movesBlocker(ActionId action) const;
  bool approachesBlocker(ActionId action) const;        // goes to grasp an object that blocked a motion
  static constexpr std::size_t kHelpfulBranching = 24;  // applicable actions beyond which some wait
  bool approachesIrrelevantObject(ActionId action) const;
  static constexpr double kIrrelevantObjectDelay = 4.0;  // priority units
  // A motion carrying one of `objects`, or going to grasp one (goal objects: goal-relevant).
  bool servesObjectOf(ActionId action, const std::set<std::string>& objects) const;
  // The frontier is empty: learning on the most failing body and retrying the failed candidates.
  bool restartAfterExhaustion();
  double motionDistance(int node_id, ActionId action) const;
  bool forksUnderObject(const std::vector<GeometricState>& geo, ActionId action) const;
  void reportProgress(bool force);
  // The chain of steps from the root to (goal_node, goal_geo); `initial` = its root geometric state.
  std::vector<SolutionStep> extractSteps(int goal_node, int goal_geo, GeometricState& initial) const;

  WorldModel& model_;
  const symbolic::GroundTask& task_;
  SearchSettings settings_;
  Deadline deadline_;
  ProgressFn progress_;
  std::vector<ActionMeaning> meanings_;
  ActionValidator validator_;
  std::shared_ptr<HeuristicService> heuristic_;  // FF values: in process or a task worker
  std::vector<double> fact_costs_;               // scratch: relaxed costs of the subgoal facts
  std::vector<bool> usable_;                     // actions with a geometric meaning
  std::vector<double> penalties_;  // dynamic heuristic: extra cost of geometrically failed actions
  std::vector<double> costs_;      // scratch: cost override
  std::vector<Node> nodes_;
  Frontier frontier_;
  std::unordered_map<symbolic::State, int, symbolic::StateHash> closed_;
  std::set<std::uint64_t> nogoods_;
  std::vector<Failure> failures_;
  std::vector<Candidate> failed_;        // every candidate that failed geometrically (retried after learning)
  std::map<std::string, int> learned_;   // learning actions per roadmap
  std::uint64_t progress_at_ = 0;        // expansions when best_h last improved (or a roadmap grew)
  std::map<std::string, int> blockers_;  // bodies that blocked motions
  std::set<symbolic::FactId> blocking_facts_;  // facts whose truth removes a blocking obstacle
  std::map<std::string, std::vector<symbolic::FactId>> on_facts_;  // object -> its `on` facts
  std::set<std::string> goal_objects_;                             // objects named in the goal
  // Objects that must move for the goal: the goal's, and (transitively) those in the way of moving them.
  std::set<std::string> relevant_;
  std::map<std::string, std::set<symbolic::FactId>> blocking_objects_;  // object -> where it blocked
  std::vector<Corridor> corridors_;  // what blocked goal motions needed (objects are put down clear of them)
  std::set<std::pair<geometry::BodyId, std::vector<std::string>>> corridor_keys_;  // (mover, blockers) seen
  std::uint32_t h_epoch_ = 0;  // bumped when the heuristic changes (roadmaps grew, new subgoals)
  // Per action: the priority hints (blocker bonus, irrelevant-object delay) and the epoch of the sets
  // they were computed from (blockers_, relevant_, blocking_facts_).
  mutable std::vector<double> hint_;
  mutable std::vector<std::uint32_t> hint_epoch_;
  std::uint32_t hint_sets_epoch_ = 1;
  SearchStats stats_;
  Clock::time_point start_ = Clock::now(), last_progress_ = Clock::now();
  // Resumable run: what the loop keeps between slices.
  bool started_ = false;
  std::optional<SearchOutcome> outcome_;  // set once the search ended
  GeometricState initial_geo_;            // the root's geometric state
  bool any_geometric_failure_ = false;
  std::optional<std::vector<SolutionStep>> repaired_;  // a goal plan without dangling approaches
  GeometricState repaired_initial_;
};

Search::SubgoalQuery Search::subgoalsOf(const symbolic::State& s) const {
  // The facts whose relaxed cost the dynamic heuristic adds as subgoals (asked in the same call, so
  // a task worker answers them from the same exploration):
  // - a fact whose truth removes an obstacle that blocked a motion (the door);
  // - for a movable object that blocked a motion from where it still stands, its other `on` facts
  //   (moving it, reached through a grasp; beyond the paper: FF alone cannot see that a wall of
  //   crates must be opened).
  SubgoalQuery q;
  for (auto f : blocking_facts_) {
    if (!s.test(f)) q.facts.push_back(f);
  }
  q.door_facts = q.facts.size();
  if (settings_.blocker_subgoals) {
    for (const auto& [object, blocked_at] : blocking_objects_) {
      if (std::none_of(blocked_at.begin(), blocked_at.end(), [&](symbolic::FactId f) { return s.test(f); }))
        continue;
      const std::size_t begin = q.facts.size();
      for (auto g : on_facts_.at(object)) {
        if (!blocked_at.count(g)) q.facts.push_back(g);
      }
      q.groups.emplace_back(begin, q.facts.size());
    }
  }
  return q;
}

template <typename CostOf>
double Search::withSubgoals(double h, const SubgoalQuery& q, const CostOf& cost_of) {
  if (h == symbolic::kInfinity) return h;
  for (std::size_t k = 0; k < q.door_facts; ++k) {
    if (cost_of(k) != symbolic::kInfinity) h += cost_of(k);
  }
  for (const auto& [begin, end] : q.groups) {
    double cheapest = symbolic::kInfinity;
    for (std::size_t k = begin; k < end; ++k) cheapest = std::min(cheapest, cost_of(k));
    if (cheapest != symbolic::kInfinity) h += cheapest;
  }
  return h;
}

double Search::evaluate(const symbolic::State& s, std::vector<ActionId>* helpful) {
  ++stats_.evaluations;
  const SubgoalQuery q = subgoalsOf(s);
  const double h = heuristic_->evaluate(s, costs_, q.facts, fact_costs_, helpful);
  return withSubgoals(h, q, [&](std::size_t k) { return fact_costs_[k]; });
}

void Search::evaluateBatch(std::span<const symbolic::State> states, std::vector<double>& out) {
  out.clear();
  if (states.empty()) return;
  stats_.evaluations += states.size();
  // One call for the batch: every state is asked the union of the subgoal facts, and each takes
  // the costs of its own (the same numbers as evaluate(), which asks only those).
  std::vector<SubgoalQuery> queries;
  queries.reserve(states.size());
  std::vector<symbolic::FactId> all;
  for (const auto& s : states) {
    queries.push_back(subgoalsOf(s));
    all.insert(all.end(), queries.back().facts.begin(), queries.back().facts.end());
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  std::vector<double> h;
  std::vector<std::vector<double>> fact_costs;
  heuristic_->evaluateBatch(states, costs_, all, h, fact_costs);
  out.resize(states.size());
  for (std::size_t i = 0; i < states.size(); ++i) {
    const auto& q = queries[i];
    out[i] = withSubgoals(h[i], q, [&](std::size_t k) {
      const auto at = std::lower_bound(all.begin(), all.end(), q.facts[k]) - all.begin();
      return fact_costs[i][static_cast<std::size_t>(at)];
    });
  }
}

void Search::refreshFrontier() {
  // A large frontier is refreshed lazily: a candidate is re-evaluated when it is picked (on B6 with 8
  // robots the frontier holds 20,000 candidates, and eager refreshes after learning actions took most
  // of the search's time). A small one eagerly: every priority is current (B1 solves more often so).
  ++h_epoch_;
  if (frontier_.size() > kEagerRefreshLimit) return;
  std::vector<symbolic::State> states;
  std::vector<Candidate*> refreshed;
  for (auto& c : frontier_.candidates()) {
    if (c.epoch == kDeferred) continue;  // still waits for its first evaluation
    states.push_back(task_.successor(nodes_[static_cast<std::size_t>(c.node)].sym, c.action));
    refreshed.push_back(&c);
  }
  std::vector<double> h;
  evaluateBatch(states, h);
  for (std::size_t i = 0; i < refreshed.size(); ++i) {
    refreshed[i]->h = h[i];
    refreshed[i]->epoch = h_epoch_;
  }
  frontier_.eraseIf([](const Candidate& c) { return c.h == symbolic::kInfinity; });
}

void Search::syncCosts() {
  for (std::size_t i = 0; i < costs_.size(); ++i) costs_[i] = task_.actions()[i].cost + penalties_[i];
}

bool Search::servesObjectOf(ActionId action, const std::set<std::string>& objects) const {
  // A motion that carries one of the objects, or goes to grasp one.
  const ActionMeaning& m = meanings_[static_cast<std::size_t>(action)];
  if (m.kind != ActionMeaning::Kind::kMotion) return false;
  const SymbolicBody* b = model_.binding().body(m.body);
  if (b != nullptr && b->kind == SymbolicBody::Kind::kComposed && objects.count(b->object)) return true;
  const PositionMeaning* to = model_.binding().position(m.to);
  return to != nullptr && to->kind == PositionKind::kGraspApproach && objects.count(to->object) != 0;
}

bool Search::movesBlocker(ActionId action) const {
  const ActionMeaning& m = meanings_[static_cast<std::size_t>(action)];
  if (!blocking_facts_.empty()) {
    for (auto f : task_.actions()[static_cast<std::size_t>(action)].add) {
      if (blocking_facts_.count(f)) return true;
    }
  }
  if (blockers_.empty()) return false;
  if (m.kind == ActionMeaning::Kind::kCompose) return blockers_.count(m.object) != 0;
  if (m.kind == ActionMeaning::Kind::kMotion) {
    if (blockers_.count(m.body)) return true;
    const SymbolicBody* b = model_.binding().body(m.body);
    return b != nullptr && b->kind == SymbolicBody::Kind::kComposed && blockers_.count(b->object) != 0;
  }
  return false;
}

bool Search::approachesBlocker(ActionId action) const {
  const ActionMeaning& m = meanings_[static_cast<std::size_t>(action)];
  if (blockers_.empty() || m.kind != ActionMeaning::Kind::kMotion) return false;
  const PositionMeaning* to = model_.binding().position(m.to);
  return to != nullptr && to->kind == PositionKind::kGraspApproach && blockers_.count(to->object) != 0;
}

double Search::priority(const Candidate& c) const {
  const auto a = static_cast<std::size_t>(c.action);
  if (hint_epoch_[a] != hint_sets_epoch_) {
    // Cached per action: the whole frontier is scanned at every pick (20,000 candidates on B6 with
    // eight robots: these set lookups by name were a quarter of the search's time).
    double hint = 0;
    if (settings_.blocker_hint && movesBlocker(c.action)) hint -= 1.5;
    if (settings_.blocker_hint && approachesIrrelevantObject(c.action)) hint += kIrrelevantObjectDelay;
    hint_[a] = hint;
    hint_epoch_[a] = hint_sets_epoch_;
  }
  return weighted(c) + penalties_[a] + hint_[a];
}

double Search::weighted(const Candidate& c) const {
  return settings_.depth_weight * c.depth + settings_.h_weight * c.h;
}

bool Search::approachesIrrelevantObject(ActionId action) const {
  // Going to grasp an object that neither the goal names nor any motion found in its way: nothing
  // says it must move (a crate of the wall that no corridor crosses). Deferred, not pruned.
  const ActionMeaning& m = meanings_[static_cast<std::size_t>(action)];
  if (m.kind != ActionMeaning::Kind::kMotion) return false;
  const PositionMeaning* to = model_.binding().position(m.to);
  if (to == nullptr || to->kind != PositionKind::kGraspApproach) return false;
  return !relevant_.count(to->object);
}

void Search::generate(int node_id) {
  ++stats_.expansions;
  if (settings_.max_depth > 0 && nodes_[static_cast<std::size_t>(node_id)].depth >= settings_.max_depth)
    return;
  std::vector<ActionId> applicable;
  const symbolic::State& sym = nodes_[static_cast<std::size_t>(node_id)].sym;
  task_.applicable(sym, applicable);
  // Many successors (B6: ~80 per state, their FF evaluations most of the search's time): evaluate
  // those through helpful actions now, defer the others with their parent's value + 1.
  std::vector<ActionId> helpful;
  double parent_h = 0;
  const bool defer = settings_.helpful_actions && applicable.size() > kHelpfulBranching;
  if (defer) {
    parent_h = evaluate(sym, &helpful);
    std::sort(helpful.begin(), helpful.end());
  }
  const auto& geo = nodes_[static_cast<std::size_t>(node_id)].geo;
  const int depth = nodes_[static_cast<std::size_t>(node_id)].depth + 1;
  // Successors in generation order; those evaluated now are evaluated in one batch (one round trip
  // to a task worker), then pushed in the same order with the same generation numbers.
  struct Pending {
    ActionId action;
    bool deferred;
  };
  std::vector<Pending> pending;
  std::vector<symbolic::State> to_evaluate;
  for (ActionId a : applicable) {
    if (!usable_[static_cast<std::size_t>(a)]) continue;
    if (forksUnderObject(geo, a)) {
      ++stats_.pruned_forks_under;
      continue;
    }
    symbolic::State succ = task_.successor(sym, a);
    if (closed_.count(succ)) continue;
    const bool deferred = defer && parent_h != symbolic::kInfinity &&
                          !std::binary_search(helpful.begin(), helpful.end(), a) && !movesBlocker(a) &&
                          !approachesBlocker(a);
    pending.push_back({a, deferred});
    if (!deferred) to_evaluate.push_back(std::move(succ));
  }
  std::vector<double> h;
  evaluateBatch(to_evaluate, h);
  std::size_t next = 0;
  for (const Pending& p : pending) {
    const double distance = settings_.distance_tiebreak ? motionDistance(node_id, p.action) : 0.0;
    if (p.deferred) {
      ++stats_.deferred;
      frontier_.add(parent_h + 1, depth, node_id, p.action, distance, kDeferred);
      continue;
    }
    const double value = h[next++];
    if (value == symbolic::kInfinity) continue;
    ++stats_.generated;
    frontier_.add(value, depth, node_id, p.action, distance, h_epoch_);
  }
}

bool Search::forksUnderObject(const std::vector<GeometricState>& geo, ActionId action) const {
  // A robot whose approach slid its forks under an object (in every geometric state of the node)
  // can only grasp it: driving anywhere else is blocked by that object (B2 seed 5: two thirds of
  // the failed validations, each with a blocker diagnosis), and an approach no grasp follows would
  // need repairing anyway.
  const ActionMeaning& m = meanings_[static_cast<std::size_t>(action)];
  if (m.kind != ActionMeaning::Kind::kMotion || geo.empty()) return false;
  return std::all_of(geo.begin(), geo.end(),
                     [&](const GeometricState& g) { return g.pending_grasp.count(m.body) != 0; });
}

double Search::motionDistance(int node_id, ActionId action) const {
  const ActionMeaning& m = meanings_[static_cast<std::size_t>(action)];
  if (m.kind != ActionMeaning::Kind::kMotion) return 0;
  const auto& gs = nodes_[static_cast<std::size_t>(node_id)].geo.front();
  auto from = gs.poses.find(m.body);
  const PositionMeaning* to = model_.binding().position(m.to);
  if (from == gs.poses.end() || to == nullptr) return 0;
  std::optional<geometry::Pose2> goal;
  if (to->kind == PositionKind::kGraspApproach) {
    if (auto o = gs.poses.find(to->object); o != gs.poses.end()) goal = o->second;
  } else if (to->kind == PositionKind::kInitial) {
    goal = model_.initialPose(m.body);
  } else if (!to->region.empty()) {
    if (const auto* r = model_.scene().region(to->region))
      goal = geometry::Pose2{(r->xmin + r->xmax) / 2, (r->ymin + r->ymax) / 2, 0};
  }
  return goal ? geometry::distance(from->second, *goal) : 0.0;
}

std::uint64_t Search::nogoodKey(int node_id, ActionId action, const GeometricState& gs) const {
  std::uint64_t k = gs.signature();
  k ^= (static_cast<std::uint64_t>(node_id) * 0x9e3779b97f4a7c15ULL) +
       static_cast<std::uint64_t>(action) * 0xc2b2ae3d27d4eb4fULL;
  k ^= static_cast<std::uint64_t>(model_.roadmapVersion()) << 48;
  return k;
}

std::vector<GeometricState> Search::tryAction(int node_id, ActionId action, ValidationFailure* failure) {
  Node& node = nodes_[static_cast<std::size_t>(node_id)];
  ValidationFailure first;
  bool have_first = false;
  for (std::size_t i = 0; i < node.geo.size() && !deadline_.expired(); ++i) {
    const std::uint64_t key = nogoodKey(node_id, action, node.geo[i]);
    if (nogoods_.count(key)) continue;
    ++stats_.validations;
    ValidationFailure f;
    auto out = validator_.apply(node.sym, action, node.geo[i], {}, 1, deadline_, &f);
    if (!out.empty()) {
      out.front().parent = static_cast<int>(i);
      return out;
    }
    nogoods_.insert(key);  // this combination is impossible: never retried
    ++stats_.nogoods;
    if (!have_first || (first.blockers.empty() && !f.blockers.empty())) {
      first = f;
      have_first = true;
    }
  }
  if (failure) *failure = first;
  return {};
}

bool Search::backPropagate(int node_id, ActionId action, const ValidationFailure& failure,
                           std::vector<GeometricState>& out) {
  ++stats_.back_propagations;
  std::vector<int> chain{node_id};
  while (static_cast<int>(chain.size()) <= settings_.backprop_depth &&
         nodes_[static_cast<std::size_t>(chain.back())].parent >= 0) {
    chain.push_back(nodes_[static_cast<std::size_t>(chain.back())].parent);
  }
  const Corridor* corridor = failure.corridor.poses.empty() ? nullptr : &failure.corridor;
  // An object lying where the robot about to take it cannot grasp it: earlier put-downs of it are
  // re-instantiated only where that robot can (the relay of B1: F2 must leave the flat box outside
  // the beam's shadow for F1).
  struct WishScope {
    ActionValidator& v;
    ~WishScope() { v.setPutDownsGraspableBy(nullptr); }
  } wish_scope{validator_};
  if (failure.ungraspable) validator_.setPutDownsGraspableBy(&*failure.ungraspable);
  int budget = settings_.backprop_budget;
  const std::size_t cap = static_cast<std::size_t>(settings_.max_geometric_states);
  // The order in which earlier motions are re-instantiated: nearest first; for an ungraspable
  // object, the motions that carried it come first (its put-downs; B1 seed 15 spent the budget on
  // F2's motions alone, which leave FB under the beam).
  std::vector<std::size_t> order;
  for (std::size_t k = 1; k < chain.size(); ++k) order.push_back(k);
  if (failure.ungraspable) {
    std::stable_partition(order.begin(), order.end(), [&](std::size_t k) {
      const SymbolicBody* b = model_.binding().body(
          meanings_[static_cast<std::size_t>(nodes_[static_cast<std::size_t>(chain[k - 1])].action)].body);
      return b != nullptr && b->kind == SymbolicBody::Kind::kComposed &&
             b->object == failure.ungraspable->object;
    });
  }
  for (std::size_t k : order) {
    if (budget <= 0 || deadline_.expired()) break;
    Node& child = nodes_[static_cast<std::size_t>(chain[k - 1])];
    const ActionMeaning& m = meanings_[static_cast<std::size_t>(child.action)];
    if (m.kind != ActionMeaning::Kind::kMotion) continue;
    // A blocked motion: only re-instantiating the blockers (or the mover) can help.
    if (!failure.blockers.empty() && corridor != nullptr) {
      const SymbolicBody* b = model_.binding().body(m.body);
      const bool relevant =
          std::any_of(failure.blockers.begin(), failure.blockers.end(), [&](const std::string& x) {
            return x == m.body || (b != nullptr && (b->object == x || b->robot == x));
          });
      if (!relevant) continue;
    }
    const Node& ancestor = nodes_[static_cast<std::size_t>(chain[k])];
    for (std::size_t i = 0; i < ancestor.geo.size() && budget > 0 && child.geo.size() < cap; ++i) {
      std::vector<geometry::Pose2> excluded;
      for (const auto& g : child.geo) {
        if (g.parent == static_cast<int>(i)) excluded.push_back(g.poses.at(m.body));
      }
      --budget;
      ++stats_.validations;
      auto alternatives = validator_.apply(ancestor.sym, child.action, ancestor.geo[i], excluded, 1,
                                           deadline_, nullptr, corridor);
      if (alternatives.empty()) continue;
      alternatives.front().parent = static_cast<int>(i);
      child.geo.push_back(std::move(alternatives.front()));
      int index = static_cast<int>(child.geo.size()) - 1;
      // Re-validate what depends on the new instance, down to the failing state (same symbolic actions).
      bool ok = true;
      for (std::size_t j = k - 1; j >= 1 && ok; --j) {
        Node& from = nodes_[static_cast<std::size_t>(chain[j])];
        Node& to = nodes_[static_cast<std::size_t>(chain[j - 1])];
        --budget;
        ++stats_.validations;
        auto next = validator_.apply(from.sym, to.action, from.geo[static_cast<std::size_t>(index)], {}, 1,
                                     deadline_, nullptr);
        if (next.empty()) {
          nogoods_.insert(nogoodKey(chain[j], to.action, from.geo[static_cast<std::size_t>(index)]));
          ok = false;
          break;
        }
        next.front().parent = index;
        to.geo.push_back(std::move(next.front()));
        index = static_cast<int>(to.geo.size()) - 1;
        if (j == 1) break;
      }
      if (!ok) continue;
      Node& failing = nodes_[static_cast<std::size_t>(node_id)];
      --budget;
      ++stats_.validations;
      auto result = validator_.apply(failing.sym, action, failing.geo[static_cast<std::size_t>(index)], {}, 1,
                                     deadline_, nullptr);
      if (!result.empty()) {
        result.front().parent = index;
        out = std::move(result);
        ++stats_.backprop_successes;
        if (failure.ungraspable) ++stats_.relay_backprops;
        return true;
      }
      nogoods_.insert(nogoodKey(node_id, action, failing.geo[static_cast<std::size_t>(index)]));
      ++stats_.nogoods;
    }
  }
  return false;
}

void Search::noteFailure(const Candidate& c, const ValidationFailure& failure) {
  ++stats_.geometric_failures;
  penalties_[static_cast<std::size_t>(c.action)] += settings_.failure_penalty;
  costs_[static_cast<std::size_t>(c.action)] = task_.actions()[static_cast<std::size_t>(c.action)].cost +
                                               penalties_[static_cast<std::size_t>(c.action)];
  for (const auto& b : failure.blockers) ++blockers_[b];
  if (servesObjectOf(c.action, relevant_)) relevant_.insert(failure.blockers.begin(), failure.blockers.end());
  ++hint_sets_epoch_;  // blockers_, relevant_ (and below blocking_facts_) changed: the hints are stale
  bool refresh = false;
  if (settings_.blocker_subgoals && servesObjectOf(c.action, goal_objects_)) {
    const symbolic::State& where = nodes_[static_cast<std::size_t>(c.node)].sym;
    // Remember the corridor (once per mover and blocker set; the newest few).
    constexpr std::size_t kMaxCorridors = 8;
    if (!failure.blockers.empty() && !failure.corridor.poses.empty() &&
        corridor_keys_.emplace(failure.corridor.body, failure.blockers).second) {
      corridors_.push_back(failure.corridor);
      if (corridors_.size() > kMaxCorridors) corridors_.erase(corridors_.begin());
    }
    for (const auto& b : failure.blockers) {
      // Goal objects are left to the goal: one delivered next to another box's place would
      // otherwise be taken away again (B6 4x12x4 seed 1: unsolved in 60 s with, 1 s without; only
      // for those already at their goal: 15 s).
      if (goal_objects_.count(b)) continue;
      auto facts = on_facts_.find(b);  // objects only
      if (facts == on_facts_.end()) continue;
      for (auto f : facts->second) {
        // No frontier refresh: on a large frontier that costs more than the stale priorities do.
        if (where.test(f)) blocking_objects_[b].insert(f);
      }
    }
  }
  for (auto obstacle : failure.blocking_obstacles) {
    const std::string& cond = model_.world().obstacleCondition(obstacle);
    std::string text = cond;
    for (auto& ch : text) {
      if (ch == '(' || ch == ')') ch = ' ';
    }
    std::istringstream in(text);
    std::string pred, arg;
    in >> pred;
    std::vector<std::string> args;
    while (in >> arg) args.push_back(arg);
    if (auto f = task_.findFact(pred, args); f && blocking_facts_.insert(*f).second) {
      refresh = true;
      ++hint_sets_epoch_;
    }
  }
  if (refresh) refreshFrontier();
  if (!failure.roadmap_body.empty()) failures_.push_back({c, failure.roadmap_body});
}

bool Search::learningWorthIt(double best_priority) const {
  if (!settings_.learning || failures_.empty() ||
      stats_.learning_actions >= static_cast<std::uint64_t>(settings_.max_learning_actions)) {
    return false;
  }
  double best = symbolic::kInfinity;
  for (const auto& f : failures_) {
    auto it = learned_.find(f.roadmap_body);
    const int n = it == learned_.end() ? 0 : it->second;
    best = std::min(best, weighted(f.candidate) + settings_.learning_cost * (1 + n));
  }
  return best < best_priority;
}

void Search::learn() {
  // Learning action: invest in the roadmap whose growth promises the most (the cheapest failed
  // candidate, counting what was already invested in that roadmap).
  std::string body;
  double best = symbolic::kInfinity;
  for (const auto& f : failures_) {
    const int n = learned_[f.roadmap_body];
    const double cost = weighted(f.candidate) + settings_.learning_cost * (1 + n);
    if (cost < best) {
      best = cost;
      body = f.roadmap_body;
    }
  }
  if (body.empty()) return;
  ++stats_.learning_actions;
  ++learned_[body];
  model_.grow(body, settings_.learning_nodes, deadline_);
  // Dynamic heuristic: what failed may succeed with the bigger roadmap.
  for (auto& p : penalties_) p *= 0.5;
  syncCosts();
  std::vector<Failure> keep;
  for (auto& f : failures_) {
    if (f.roadmap_body == body) {
      frontier_.readd(f.candidate);
    } else {
      keep.push_back(f);
    }
  }
  failures_ = std::move(keep);
  refreshFrontier();
}

bool Search::restartAfterExhaustion() {
  // Every candidate failed geometrically with the roadmaps as they are. Rather than give up, grow the
  // roadmap of the body whose motions failed most (per investment so far) and retry every failed
  // candidate: the lazy choices and the nogoods (keyed by roadmap version) change with the roadmap.
  if (!settings_.learning || failed_.empty() ||
      stats_.learning_actions >= static_cast<std::uint64_t>(settings_.max_learning_actions)) {
    return false;
  }
  std::map<std::string, int> failures;
  for (const auto& c : failed_) {
    const ActionMeaning& m = meanings_[static_cast<std::size_t>(c.action)];
    if (m.kind == ActionMeaning::Kind::kMotion) ++failures[model_.roadmapKey(m.body)];
  }
  std::string body;
  double best = 0;
  for (const auto& [b, n] : failures) {
    const double score = n / (1.0 + learned_[b]);
    if (score > best) {
      best = score;
      body = b;
    }
  }
  if (body.empty()) return false;
  ++stats_.learning_actions;
  ++learned_[body];
  model_.grow(body, settings_.learning_nodes, deadline_);
  for (auto& p : penalties_) p *= 0.5;
  syncCosts();
  for (const auto& c : failed_) {
    if (!closed_.count(task_.successor(nodes_[static_cast<std::size_t>(c.node)].sym, c.action)))
      frontier_.readd(c);
  }
  failed_.clear();
  failures_.clear();
  refreshFrontier();
  return !frontier_.empty();
}

void Search::reportProgress(bool force) {
  if (!progress_) return;
  auto now = Clock::now();
  if (!force && now - last_progress_ < std::chrono::milliseconds(500)) return;
  last_progress_ = now;
  stats_.seconds = std::chrono::duration<double>(now - start_).count();
  stats_.roadmap_nodes = model_.totalNodes();
  progress_(stats_, frontier_.size());
}

std::vector<SolutionStep> Search::extractSteps(int goal_node, int goal_geo, GeometricState& initial) const {
  std::vector<SolutionStep> steps;
  int n = goal_node, g = goal_geo;
  while (n > 0) {
    const Node& node = nodes_[static_cast<std::size_t>(n)];
    steps.push_back({node.action, node.geo[static_cast<std::size_t>(g)]});
    g = node.geo[static_cast<std::size_t>(g)].parent;
    n = node.parent;
  }
  std::reverse(steps.begin(), steps.end());
  initial = nodes_[0].geo[static_cast<std::size_t>(g)];  // the root geometric state the chain starts from
  return steps;
}

bool Search::start() {
  started_ = true;
  auto initial = model_.initialGeometricState();
  if (!initial.isOk()) {
    outcome_.emplace();
    outcome_->status = initial.status();
    return true;
  }
  initial_geo_ = *initial;
  Node root;
  root.sym = task_.initialState();
  root.geo.push_back(*initial);
  root.h = evaluate(root.sym);
  stats_.best_h = root.h;
  if (root.h == symbolic::kInfinity) {
    outcome_.emplace();
    outcome_->initial = initial_geo_;
    outcome_->status = notFound("the goal is symbolically unreachable (relaxed plan does not exist)");
    outcome_->stats = stats_;
    return true;
  }
  closed_.emplace(root.sym, 0);
  nodes_.push_back(std::move(root));
  if (task_.isGoal(nodes_[0].sym)) {
    outcome_ = finish(0, 0);
    return true;
  }
  generate(0);
  return false;
}

std::optional<SearchOutcome> Search::run(std::uint64_t expansions, std::uint64_t validations) {
  if (outcome_) return outcome_;
  if (!started_ && start()) return outcome_;
  const std::uint64_t pause_at = expansions == 0 ? 0 : stats_.expansions + expansions;
  const std::uint64_t pause_at_validation = validations == 0 ? 0 : stats_.validations + validations;
  Status status;
  while (true) {
    if (deadline_.expired()) {
      status = deadlineStatus(deadline_);
      break;
    }
    if (settings_.max_expansions > 0 && stats_.expansions >= settings_.max_expansions) {
      status = deadlineExceeded("expansion budget reached");
      break;
    }
    if ((pause_at > 0 && stats_.expansions >= pause_at) ||
        (pause_at_validation > 0 && stats_.validations >= pause_at_validation)) {
      stats_.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
      return std::nullopt;
    }
    reportProgress(false);
    // The best candidate of the whole frontier (priorities are dynamic: recomputed each time).
    double best_p = symbolic::kInfinity;
    const std::size_t best = frontier_.best([this](const Candidate& c) { return priority(c); }, &best_p);
    if (best != Frontier::npos && frontier_[best].epoch != h_epoch_) {
      // Picked with a stale value: re-evaluate it and pick again.
      Candidate& stale = frontier_[best];
      stale.h = evaluate(task_.successor(nodes_[static_cast<std::size_t>(stale.node)].sym, stale.action));
      stale.epoch = h_epoch_;
      if (stale.h == symbolic::kInfinity) frontier_.take(best);
      continue;
    }
    // A plateau (no better h for many expansions) while motions fail for want of roadmap: searching
    // on is worth less than its estimate says, invest in the roadmap.
    const bool plateau =
        stats_.expansions - progress_at_ >= static_cast<std::uint64_t>(settings_.plateau_expansions);
    if (learningWorthIt(plateau || best == Frontier::npos ? symbolic::kInfinity : best_p)) {
      learn();
      progress_at_ = stats_.expansions;
      continue;
    }
    if (best == Frontier::npos && restartAfterExhaustion()) continue;
    if (best == Frontier::npos) {
      status = any_geometric_failure_
                   ? failedPrecondition("geometric validation failed in every explored state")
                   : notFound("symbolically unsolvable: the search space is exhausted");
      break;
    }
    const Candidate c = frontier_.take(best);
    symbolic::State succ = task_.successor(nodes_[static_cast<std::size_t>(c.node)].sym, c.action);
    if (closed_.count(succ)) continue;
    ValidationFailure failure;
    std::vector<GeometricState> geo = tryAction(c.node, c.action, &failure);
    if (geo.empty() && settings_.back_propagation) backPropagate(c.node, c.action, failure, geo);
    if (settings_.trace) {
      std::string where;  // where an ungrasp put its object down
      const ActionMeaning& m = meanings_[static_cast<std::size_t>(c.action)];
      if (!geo.empty() && m.kind == ActionMeaning::Kind::kDecompose) {
        if (auto o = geo.front().poses.find(m.object); o != geo.front().poses.end()) {
          char buf[64];
          std::snprintf(buf, sizeof buf, " at (%.2f, %.2f, %.2f)", o->second.x, o->second.y, o->second.yaw);
          where = buf;
        }
      }
      std::fprintf(stderr, "  node %d depth %d h %.1f p %.1f %s -> %s%s%s%s\n", c.node, c.depth, c.h, best_p,
                   task_.actions()[static_cast<std::size_t>(c.action)].toString().c_str(),
                   geo.empty() ? "FAIL " : "ok", where.c_str(), geo.empty() ? failure.message.c_str() : "",
                   blockerList(failure).c_str());
    }
    if (geo.empty()) {
      any_geometric_failure_ = true;
      noteFailure(c, failure);
      failed_.push_back(c);
      continue;
    }
    Node child;
    child.sym = std::move(succ);
    child.parent = c.node;
    child.action = c.action;
    child.depth = c.depth;
    child.h = c.h;
    child.geo = std::move(geo);
    const int id = static_cast<int>(nodes_.size());
    closed_.emplace(child.sym, id);
    if (child.h < stats_.best_h) progress_at_ = stats_.expansions;
    stats_.best_h = std::min(stats_.best_h, child.h);
    nodes_.push_back(std::move(child));
    if (task_.isGoal(nodes_.back().sym)) {
      // Accepted once every approach that slid forks under an object is followed by its grasp
      // (the plan validator's rule): repaired to a stand-off pose where not; else search on.
      GeometricState initial_geo;
      auto steps = extractSteps(id, 0, initial_geo);
      int regrasped = 0;
      if (auto fixed =
              repairApproaches(model_, validator_, meanings_, initial_geo, steps, deadline_, &regrasped)) {
        if (fixed->size() != steps.size() || !unjustifiedApproaches(steps, meanings_).empty())
          ++stats_.repaired_approaches;
        stats_.regrasped_approaches += static_cast<std::uint64_t>(regrasped);
        repaired_ = std::move(*fixed);
        repaired_initial_ = std::move(initial_geo);
        outcome_ = finish(id, 0);
        return outcome_;
      }
      ++stats_.dangling_goals;
      if (settings_.trace) {
        std::fprintf(stderr, "  goal state %d: an approach with forks under an object cannot be repaired\n",
                     id);
        for (std::size_t i : unjustifiedApproaches(steps, meanings_))
          std::fprintf(stderr, "    step %zu/%zu %s\n", i, steps.size(),
                       task_.actions()[static_cast<std::size_t>(steps[i].action)].toString().c_str());
      }
    }
    generate(id);
  }
  outcome_.emplace();
  outcome_->status = status;
  outcome_->initial = initial_geo_;
  stats_.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
  stats_.roadmap_nodes = model_.totalNodes();
  stats_.roadmaps = model_.roadmapCount();
  stats_.corridor_searches = validator_.stats().corridor_searches;
  reportProgress(true);
  outcome_->stats = stats_;
  return outcome_;
}

SearchOutcome Search::finish(int goal_node, int goal_geo) {
  SearchOutcome outcome;
  stats_.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
  stats_.roadmap_nodes = model_.totalNodes();
  stats_.roadmaps = model_.roadmapCount();
  stats_.corridor_searches = validator_.stats().corridor_searches;
  reportProgress(true);
  outcome.status = Status::ok();
  if (repaired_) {
    outcome.initial = std::move(repaired_initial_);
    outcome.steps = std::move(*repaired_);
    repaired_.reset();
  } else {
    outcome.steps = extractSteps(goal_node, goal_geo, outcome.initial);
  }
  outcome.stats = stats_;
  return outcome;
}

}  // namespace

SearchOutcome hybridSearch(WorldModel& model, const SearchSettings& settings, const Deadline& deadline,
                           const ProgressFn& progress) {
  Search search(model, settings, deadline, progress);
  return *search.run(0, 0);
}

struct HybridSearch::Impl {
  Impl(WorldModel& model, const SearchSettings& settings, const Deadline& deadline,
       const ProgressFn& progress)
      : search(model, settings, deadline, progress) {}
  Search search;  // not movable: its validator refers to its action meanings
};

HybridSearch::HybridSearch(WorldModel& model, const SearchSettings& settings, const Deadline& deadline,
                           const ProgressFn& progress)
    : impl_(std::make_unique<Impl>(model, settings, deadline, progress)) {}

HybridSearch::~HybridSearch() = default;

std::optional<SearchOutcome> HybridSearch::run(std::uint64_t expansions, std::uint64_t validations) {
  return impl_->search.run(expansions, validations);
}

bool HybridSearch::done() const { return impl_->search.ended(); }

Status deadlineStatus(const Deadline& deadline) {
  return deadline.cancelled() ? cancelled("search cancelled") : deadlineExceeded("time limit reached");
}

const SearchStats& HybridSearch::stats() const { return impl_->search.stats(); }

}  // namespace asymov::hybrid
