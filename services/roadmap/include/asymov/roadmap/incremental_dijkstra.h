// IncrementalDijkstra: single-source graph distances on an undirected roadmap graph, computed lazily
// and resumed across queries. The visibility-PRM useful-cycle test (Nieuwenhuisen & Overmars 2004)
// asks, for one new sample, "is b within t of a in the graph?" for several b near the same a; one
// search from a serves all of them, settling only as far as the largest limit asked so far.
// Flat, generation-stamped arrays: no hash maps, no per-query allocation once warmed up.
#pragma once

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace asymov::roadmap {

class IncrementalDijkstra {
 public:
  using Adjacency = std::vector<std::vector<std::pair<int, int>>>;  // node -> (neighbour, edge)
  static constexpr double kUnreached = std::numeric_limits<double>::infinity();

  // Starts a new search from `source` over a graph of `node_count` nodes (previous results dropped).
  void reset(int source, std::size_t node_count);
  int source() const { return source_; }
  // Graph distance from the source to `target` if it is at most `limit`, else kUnreached. The graph
  // must not change between reset() and the queries. Edge lengths: edge_length[edge] (>= 0).
  double distanceWithin(int target, double limit, const Adjacency& adjacency,
                        const std::vector<double>& edge_length);
  std::size_t settledCount() const { return settled_count_; }

 private:
  bool isSettled(int n) const { return settled_[static_cast<std::size_t>(n)] == generation_; }
  bool isReached(int n) const { return reached_[static_cast<std::size_t>(n)] == generation_; }

  int source_ = -1;
  std::uint32_t generation_ = 0;
  std::vector<double> dist_;
  std::vector<std::uint32_t> reached_, settled_;  // == generation_ when valid for this search
  std::vector<std::pair<double, int>> heap_;      // min-heap on distance
  std::size_t settled_count_ = 0;
};

}  // namespace asymov::roadmap
