// IncrementalDijkstra implementation (see incremental_dijkstra.h).
#include "asymov/roadmap/incremental_dijkstra.h"

#include <algorithm>
#include <functional>

namespace asymov::roadmap {

void IncrementalDijkstra::reset(int source, std::size_t node_count) {
  if (reached_.size() < node_count) {
    reached_.resize(node_count, 0);
    settled_.resize(node_count, 0);
    dist_.resize(node_count, 0.0);
  }
  if (++generation_ == 0) {  // wrapped: invalidate every stamp
    std::fill(reached_.begin(), reached_.end(), 0);
    std::fill(settled_.begin(), settled_.end(), 0);
    generation_ = 1;
  }
  source_ = source;
  settled_count_ = 0;
  heap_.clear();
  if (source < 0 || static_cast<std::size_t>(source) >= node_count) return;
  reached_[static_cast<std::size_t>(source)] = generation_;
  dist_[static_cast<std::size_t>(source)] = 0.0;
  heap_.emplace_back(0.0, source);
}

double IncrementalDijkstra::distanceWithin(int target, double limit, const Adjacency& adjacency,
                                           const std::vector<double>& edge_length) {
  if (target < 0 || static_cast<std::size_t>(target) >= reached_.size()) return kUnreached;
  const auto at = [](int n) { return static_cast<std::size_t>(n); };
  if (isSettled(target)) return dist_[at(target)] <= limit ? dist_[at(target)] : kUnreached;
  const auto greater = std::greater<std::pair<double, int>>();
  while (!heap_.empty()) {
    const auto [d, n] = heap_.front();
    if (isSettled(n) || d > dist_[at(n)]) {  // stale entry
      std::pop_heap(heap_.begin(), heap_.end(), greater);
      heap_.pop_back();
      continue;
    }
    if (d > limit) return kUnreached;  // the target is further than limit; keep the frontier for later
    std::pop_heap(heap_.begin(), heap_.end(), greater);
    heap_.pop_back();
    settled_[at(n)] = generation_;
    ++settled_count_;
    for (const auto& [m, edge] : adjacency[at(n)]) {
      if (isSettled(m)) continue;
      const double nd = d + edge_length[at(edge)];
      if (!isReached(m) || nd < dist_[at(m)]) {
        reached_[at(m)] = generation_;
        dist_[at(m)] = nd;
        heap_.emplace_back(nd, m);
        std::push_heap(heap_.begin(), heap_.end(), greater);
      }
    }
    if (n == target) return d;
  }
  return kUnreached;
}

}  // namespace asymov::roadmap
