// Frontier: the open list of the hybrid search — candidates (a hybrid state and an action not
// validated yet) and the order in which they are picked: the lowest priority of the whole frontier
// (the search backtracks to the best state anywhere), ties broken deeper first (hill climbing), then
// the shorter motion, then the newest. Priorities are dynamic (the search recomputes them at every
// pick), so the list is scanned rather than kept in a heap.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "asymov/symbolic/heuristic.h"
#include "asymov/symbolic/task.h"

namespace asymov::hybrid::internal {

struct Candidate {
  double h;             // heuristic of the successor when generated
  int depth;            // of the successor
  std::uint64_t order;  // generation order
  int node;             // parent hybrid state
  symbolic::ActionId action;
  double distance = 0;      // roadmap-distance estimate of a motion (tie-break, beyond the paper)
  std::uint32_t epoch = 0;  // heuristic epoch h was computed in (stale ones are re-evaluated when picked)
};

// The epoch of a candidate not evaluated yet (h estimated from its parent's): never current.
constexpr std::uint32_t kDeferred = 0xffffffffU;

class Frontier {
 public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  // A new candidate, numbered in generation order.
  void add(double h, int depth, int node, symbolic::ActionId action, double distance, std::uint32_t epoch) {
    items_.push_back({h, depth, next_order_++, node, action, distance, epoch});
  }
  // A candidate again (retried after learning), with its number.
  void readd(const Candidate& c) { items_.push_back(c); }

  std::size_t size() const { return items_.size(); }
  bool empty() const { return items_.empty(); }
  Candidate& operator[](std::size_t i) { return items_[i]; }
  std::vector<Candidate>& candidates() { return items_; }

  // The index of the candidate to pick by priority(c) (lower first, then the ties above), npos when
  // empty; *best_priority = its priority (kInfinity when empty).
  template <typename PriorityFn>
  std::size_t best(const PriorityFn& priority, double* best_priority) const {
    std::size_t best = npos;
    double best_p = symbolic::kInfinity;
    for (std::size_t i = 0; i < items_.size(); ++i) {
      const double p = priority(items_[i]);
      if (best == npos || p < best_p || (p == best_p && before(items_[i], items_[best]))) {
        best = i;
        best_p = p;
      }
    }
    *best_priority = best_p;
    return best;
  }
  // Removes candidate i (the last takes its place) and returns it.
  Candidate take(std::size_t i) {
    Candidate c = items_[i];
    items_[i] = items_.back();
    items_.pop_back();
    return c;
  }
  template <typename Pred>
  void eraseIf(const Pred& pred) {
    std::erase_if(items_, pred);
  }

 private:
  // Ties of priority: deeper first (hill climbing), then the shorter motion, then the newest.
  static bool before(const Candidate& x, const Candidate& y) {
    if (x.depth != y.depth) return x.depth > y.depth;
    if (x.distance != y.distance) return x.distance < y.distance;
    return x.order > y.order;
  }

  std::vector<Candidate> items_;
  std::uint64_t next_order_ = 0;
};

}  // namespace asymov::hybrid::internal
