// Shared pieces of the search engines (private).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <queue>
#include <span>
#include <vector>

#include "asymov/core/process_memory.h"
#include "asymov/symbolic/search.h"

namespace asymov::symbolic::internal {

// What every engine needs: the task, options, deadline, statistics sink.
struct SearchContext {
  std::shared_ptr<const GroundTask> task;
  const SearchOptions& options;
  const Deadline& deadline;
  SearchResult& result;
  std::uint32_t tick = 0;

  std::span<const double> costOverride() const { return options.cost_override; }
  bool usable(ActionId a) const {
    return options.cost_override.empty() || !std::isinf(options.cost_override[static_cast<std::size_t>(a)]);
  }
  // Checks the deadline every 32 calls and the memory limit on the first and every 4,096th; sets
  // result.status when it stops the search.
  bool stopRequested() {
    if ((++tick & 4095U) == 1 && options.memory_limit_mb > 0) {
      const std::size_t rss = residentMegabytes();
      if (rss > options.memory_limit_mb) {
        result.status =
            resourceExhausted("memory limit reached: " + std::to_string(rss) + " MiB resident, limit " +
                              std::to_string(options.memory_limit_mb) + " MiB");
        return true;
      }
    }
    if ((tick & 31U) != 0) return false;
    if (!deadline.expired()) return false;
    result.status =
        deadline.cancelled() ? cancelled("search cancelled") : deadlineExceeded("search time limit reached");
    return true;
  }
  // What an action adds to g: its cost (or the override), 1 each in a task without action costs.
  double actionCost(ActionId a) const {
    if (!options.cost_override.empty()) return options.cost_override[static_cast<std::size_t>(a)];
    return task->usesActionCosts() ? task->actions()[static_cast<std::size_t>(a)].cost : 1.0;
  }
  CostType heuristicCostType(bool for_wastar) const {
    if (!task->usesActionCosts()) return CostType::kUnit;
    return for_wastar ? CostType::kActionCost : CostType::kPlusOne;
  }
};

// An open-list entry of the lazy engines (deferred evaluation): the successor of `parent` by
// `action`, keyed by the parent's heuristic value, ties broken by insertion order (FIFO).
struct LazyEntry {
  double key;
  std::uint64_t order;
  std::int32_t parent;
  ActionId action;
  bool operator>(const LazyEntry& o) const { return key != o.key ? key > o.key : order > o.order; }
};
using LazyQueue = std::priority_queue<LazyEntry, std::vector<LazyEntry>, std::greater<>>;

// The same order as LazyQueue (lowest key first, FIFO among equal keys) for integral keys >= 0,
// in 8 bytes an entry instead of 24: one FIFO bucket per key (LAMA's queues: unit-cost h_FF and
// landmark counts are integers). Memory per generated successor is what limits lazy search.
class BucketLazyQueue {
 public:
  struct Item {
    std::int32_t parent;
    ActionId action;
  };
  bool empty() const { return size_ == 0; }
  void push(double key, std::int32_t parent, ActionId action) {
    const auto k = static_cast<std::size_t>(key);
    if (k >= buckets_.size()) buckets_.resize(k + 1);
    buckets_[k].push_back({parent, action});
    if (k < lowest_) lowest_ = k;
    ++size_;
  }
  // The first entry of the lowest key (queue must not be empty).
  Item pop() {
    while (buckets_[lowest_].empty()) ++lowest_;
    Item item = buckets_[lowest_].front();
    buckets_[lowest_].pop_front();
    --size_;
    return item;
  }

 private:
  std::vector<std::deque<Item>> buckets_;
  std::size_t lowest_ = 0, size_ = 0;
};

// The plan to state `id`, following parent ids back to the root (parent -1).
inline std::vector<ActionId> tracePlan(const std::vector<std::int32_t>& parent,
                                       const std::vector<ActionId>& via, std::int32_t id) {
  std::vector<ActionId> plan;
  while (parent[static_cast<std::size_t>(id)] >= 0) {
    plan.push_back(via[static_cast<std::size_t>(id)]);
    id = parent[static_cast<std::size_t>(id)];
  }
  std::reverse(plan.begin(), plan.end());
  return plan;
}

enum class EhcOutcome {
  kSolved,   // result.plan / status set
  kFailed,   // a plateau could not be escaped (or exceeded the plateau limit)
  kStopped,  // deadline or cancellation; result.status set
  kDeadEnd,  // the initial state is a relaxed dead end: unsolvable
};
// Enforced hill-climbing with helpful actions.
EhcOutcome runEnforcedHillClimbing(SearchContext& ctx);
// Lazy greedy best-first search with helpful-action queue (FF's fallback, Fast Downward's lazy GBFS);
// with weight > 0, lazy weighted A* (key g + weight * h, cheaper paths re-open states; LAMA's
// improvement iterations), both pruning paths whose g reaches options.cost_bound.
void runGreedyBestFirst(SearchContext& ctx, double weight = 0);
// Eager weighted A* with re-opening.
void runWeightedAStar(SearchContext& ctx);
// LAMA's first search: lazy GBFS alternating h_FF and landmark-count queues with preferred operators.
void runLandmarkGreedy(SearchContext& ctx);

}  // namespace asymov::symbolic::internal
