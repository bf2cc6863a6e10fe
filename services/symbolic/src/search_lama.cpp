// LAMA's first search (Richter & Westphal 2010, JAIR 39, section 3.3): lazy greedy best-first search
// with deferred evaluation, alternating four open lists — h_FF, h_FF preferred, landmark count, landmark
// count preferred — with preferred operators from both heuristics and a boost of the preferred lists
// whenever either heuristic reaches a new best value (Richter & Helmert 2009).
#include <algorithm>
#include <array>
#include <queue>

#include "asymov/symbolic/landmarks.h"
#include "search_internal.h"
#include "state_registry.h"

namespace asymov::symbolic::internal {
namespace {

// Added to a preferred list's priority advantage on progress (Fast Downward's boost=1000).
constexpr int kPreferredBoost = 1000;

enum QueueId : std::size_t { kFf = 0, kFfPreferred = 1, kLm = 2, kLmPreferred = 3, kNumQueues = 4 };

}  // namespace

void runLandmarkGreedy(SearchContext& ctx) {
  const GroundTask& task = *ctx.task;
  const LandmarkGraph graph(task);
  if (graph.unreachableLandmark()) {
    ctx.result.status = notFound("no plan: a landmark of the goal is relaxed-unreachable");
    return;
  }
  const LandmarkCountHeuristic lm(task, graph);
  // Unit costs, as LAMA's first iteration: with action costs in the heuristic, greedy search wanders on
  // plateaus of expensive actions (elevators p10: 223,229 expansions with cost+1, 1,221 with unit costs).
  FFHeuristic ff(ctx.task, CostType::kUnit);
  StateRegistry registry(task.initialState().numWords());
  std::vector<std::int32_t> parent;
  std::vector<ActionId> via;
  std::vector<std::uint64_t> reached_store;        // lm.words() words per registered state
  std::array<BucketLazyQueue, kNumQueues> queues;  // keys: unit-cost h_FF and landmark counts
  std::array<int, kNumQueues> priority{};
  double best_ff = kInfinity, best_lm = kInfinity;
  std::vector<ActionId> applicable, lm_preferred;
  std::vector<std::uint8_t> preferred(task.numActions(), 0);
  State state, succ;
  const std::size_t words = lm.words();

  queues[kFf].push(0, -1, -1);
  while (true) {
    if (ctx.stopRequested()) return;
    std::size_t pick = kNumQueues;
    for (std::size_t q = 0; q < kNumQueues; ++q)
      if (!queues[q].empty() && (pick == kNumQueues || priority[q] < priority[pick])) pick = q;
    if (pick == kNumQueues) break;
    const BucketLazyQueue::Item e = queues[pick].pop();
    ++priority[pick];

    LandmarkSet reached;
    if (e.parent < 0) {
      state = task.initialState();
      reached = lm.initialReached(state);
    } else {
      registry.unpack(e.parent, state);
      task.successorInPlace(state, e.action, succ);
      std::swap(state, succ);
    }
    auto [id, is_new] = registry.insert(state);
    if (!is_new) continue;  // states enter the registry when expanded: seen = closed
    if (e.parent >= 0) {
      const auto* p = reached_store.data() + static_cast<std::size_t>(e.parent) * words;
      reached = lm.reachedAfter(LandmarkSet(p, p + words), state);
    }
    parent.push_back(e.parent);
    via.push_back(e.action);
    reached_store.insert(reached_store.end(), reached.begin(), reached.end());

    if (task.isGoal(state)) {
      ctx.result.plan = tracePlan(parent, via, id);
      ctx.result.status = Status::ok();
      ctx.result.states_stored = registry.size();
      return;
    }
    HeuristicResult r = ff.evaluate(state, ctx.costOverride());
    ++ctx.result.evaluations;
    if (r.dead_end) continue;
    const double h_lm = lm.value(state, reached);
    ++ctx.result.expansions;
    if (r.h < best_ff || h_lm < best_lm) {
      best_ff = std::min(best_ff, r.h);
      best_lm = std::min(best_lm, h_lm);
      priority[kFfPreferred] -= kPreferredBoost;
      priority[kLmPreferred] -= kPreferredBoost;
    }
    task.applicable(state, applicable);
    if (ctx.options.helpful_actions) {
      for (ActionId a : r.helpful_actions) preferred[static_cast<std::size_t>(a)] = 1;
      lm.preferredOperators(state, reached, applicable, lm_preferred);
      for (ActionId a : lm_preferred) preferred[static_cast<std::size_t>(a)] = 1;
    }
    for (ActionId a : applicable) {
      if (!ctx.usable(a)) continue;
      ++ctx.result.generated;
      queues[kFf].push(r.h, id, a);
      queues[kLm].push(h_lm, id, a);
      if (preferred[static_cast<std::size_t>(a)]) {
        queues[kFfPreferred].push(r.h, id, a);
        queues[kLmPreferred].push(h_lm, id, a);
      }
    }
    for (ActionId a : r.helpful_actions) preferred[static_cast<std::size_t>(a)] = 0;
    for (ActionId a : lm_preferred) preferred[static_cast<std::size_t>(a)] = 0;
  }
  ctx.result.states_stored = registry.size();
  ctx.result.status = notFound("no plan: search space exhausted");
}

}  // namespace asymov::symbolic::internal
