// Best-first engines: lazy greedy best-first search with a helpful-action queue (FF's complete
// fallback; Richter & Helmert 2009 "Preferred operators and deferred evaluation") and eager
// weighted A* with re-opening (Pohl 1970).
#include <algorithm>
#include <cmath>
#include <queue>

#include "search_internal.h"
#include "state_registry.h"

namespace asymov::symbolic::internal {
void runGreedyBestFirst(SearchContext& ctx, double weight) {
  const GroundTask& task = *ctx.task;
  FFHeuristic heuristic(ctx.task, ctx.heuristicCostType(false));
  StateRegistry registry(task.initialState().numWords());
  std::vector<std::int32_t> parent;
  std::vector<ActionId> via;
  std::vector<std::uint8_t> closed;
  std::vector<double> g;  // cost of the best path found to each registered state
  LazyQueue open, preferred;
  std::uint64_t order = 0;
  int open_priority = 0, preferred_priority = 0;
  double best_h = kInfinity;
  std::vector<ActionId> applicable;
  std::vector<std::uint8_t> is_helpful(task.numActions(), 0);
  State state, succ;

  // The initial state is "popped" first as the successor of nothing.
  open.push({0, order++, -1, -1});
  while (!open.empty() || !preferred.empty()) {
    if (ctx.stopRequested()) return;
    bool use_preferred = !preferred.empty() && (open.empty() || preferred_priority <= open_priority);
    LazyEntry e;
    if (use_preferred) {
      e = preferred.top();
      preferred.pop();
      ++preferred_priority;
    } else {
      e = open.top();
      open.pop();
      ++open_priority;
    }
    double new_g = 0;
    if (e.parent < 0) {
      state = task.initialState();
    } else {
      new_g = g[static_cast<std::size_t>(e.parent)] + ctx.actionCost(e.action);
      if (new_g >= ctx.options.cost_bound) continue;  // cannot improve on the incumbent
      registry.unpack(e.parent, state);
      task.successorInPlace(state, e.action, succ);
      std::swap(state, succ);
    }
    auto [id, is_new] = registry.insert(state);
    if (is_new) {
      parent.push_back(e.parent);
      via.push_back(e.action);
      closed.push_back(0);
      g.push_back(new_g);
    } else if (weight > 0 && new_g < g[static_cast<std::size_t>(id)]) {
      // Weighted A*: a cheaper path re-opens the state.
      parent[static_cast<std::size_t>(id)] = e.parent;
      via[static_cast<std::size_t>(id)] = e.action;
      g[static_cast<std::size_t>(id)] = new_g;
      closed[static_cast<std::size_t>(id)] = 0;
    }
    if (closed[static_cast<std::size_t>(id)]) continue;
    closed[static_cast<std::size_t>(id)] = 1;
    if (task.isGoal(state)) {
      ctx.result.plan = tracePlan(parent, via, id);
      ctx.result.status = Status::ok();
      ctx.result.states_stored = registry.size();
      return;
    }
    HeuristicResult r = heuristic.evaluate(state, ctx.costOverride());
    ++ctx.result.evaluations;
    if (r.dead_end) continue;
    ++ctx.result.expansions;
    if (r.h < best_h) {
      best_h = r.h;
      preferred_priority -= 1000;  // boost helpful successors on progress
    }
    task.applicable(state, applicable);
    if (ctx.options.helpful_actions)
      for (ActionId a : r.helpful_actions) is_helpful[static_cast<std::size_t>(a)] = 1;
    for (ActionId a : applicable) {
      if (!ctx.usable(a)) continue;
      ++ctx.result.generated;
      const double key = weight > 0 ? new_g + ctx.actionCost(a) + weight * r.h : r.h;
      LazyEntry child{key, order++, id, a};
      if (is_helpful[static_cast<std::size_t>(a)])
        preferred.push(child);
      else
        open.push(child);
    }
    for (ActionId a : r.helpful_actions) is_helpful[static_cast<std::size_t>(a)] = 0;
  }
  ctx.result.states_stored = registry.size();
  ctx.result.status = notFound("no plan: search space exhausted");
}

void runWeightedAStar(SearchContext& ctx) {
  const GroundTask& task = *ctx.task;
  RelaxedHeuristic heuristic(ctx.task, RelaxedHeuristic::Kind::kFF, ctx.heuristicCostType(true));
  const double w = ctx.options.weight;
  StateRegistry registry(task.initialState().numWords());
  std::vector<std::int32_t> parent;
  std::vector<ActionId> via;
  std::vector<double> g, h;
  struct Entry {
    double f, h;
    std::uint64_t order;
    std::int32_t id;
    double g;
    bool operator>(const Entry& o) const {
      if (f != o.f) return f > o.f;
      if (h != o.h) return h > o.h;
      return order > o.order;
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  std::uint64_t order = 0;
  std::vector<ActionId> applicable;
  State state, succ;

  auto [root, fresh] = registry.insert(task.initialState());
  (void)fresh;
  parent.push_back(-1);
  via.push_back(-1);
  g.push_back(0);
  double h0 = heuristic.value(task.initialState(), ctx.costOverride());
  ++ctx.result.evaluations;
  h.push_back(h0);
  if (std::isinf(h0)) {
    ctx.result.status = notFound("no plan: the goal is relaxed-unreachable from the initial state");
    return;
  }
  open.push({w * h0, h0, order++, root, 0});
  while (!open.empty()) {
    if (ctx.stopRequested()) return;
    Entry e = open.top();
    open.pop();
    if (e.g > g[static_cast<std::size_t>(e.id)]) continue;  // stale entry
    registry.unpack(e.id, state);
    if (task.isGoal(state)) {
      ctx.result.plan = tracePlan(parent, via, e.id);
      ctx.result.status = Status::ok();
      ctx.result.states_stored = registry.size();
      return;
    }
    ++ctx.result.expansions;
    task.applicable(state, applicable);
    for (ActionId a : applicable) {
      if (!ctx.usable(a)) continue;
      const double cost = ctx.actionCost(a);
      task.successorInPlace(state, a, succ);
      ++ctx.result.generated;
      double new_g = e.g + cost;
      if (new_g >= ctx.options.cost_bound) continue;  // cannot improve on the incumbent
      auto [sid, is_new] = registry.insert(succ);
      if (is_new) {
        parent.push_back(e.id);
        via.push_back(a);
        g.push_back(new_g);
        double hv = heuristic.value(succ, ctx.costOverride());
        ++ctx.result.evaluations;
        h.push_back(hv);
        if (std::isinf(hv)) continue;
        open.push({new_g + w * hv, hv, order++, sid, new_g});
      } else if (new_g < g[static_cast<std::size_t>(sid)] && !std::isinf(h[static_cast<std::size_t>(sid)])) {
        g[static_cast<std::size_t>(sid)] = new_g;
        parent[static_cast<std::size_t>(sid)] = e.id;
        via[static_cast<std::size_t>(sid)] = a;
        double hv = h[static_cast<std::size_t>(sid)];
        open.push({new_g + w * hv, hv, order++, sid, new_g});
      }
    }
  }
  ctx.result.states_stored = registry.size();
  ctx.result.status = notFound("no plan: search space exhausted");
}

}  // namespace asymov::symbolic::internal
