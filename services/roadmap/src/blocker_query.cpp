// Roadmap::fewestBlockersPath: the path that crosses the fewest movable bodies (which ones must be
// moved for a blocked motion, and the corridor they must leave free).
#include <algorithm>
#include <limits>
#include <queue>

#include "asymov/roadmap/roadmap.h"

namespace asymov::roadmap {

std::optional<Roadmap::BlockedPath> Roadmap::fewestBlockersPath(
    NodeId start, std::span<const NodeId> targets, std::span<const geometry::PlacedBody> fixed,
    std::span<const geometry::PlacedBody> movable, std::span<const double> penalty, const Deadline& deadline,
    std::span<const BodyId> allow_overlap_with) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const auto n = static_cast<NodeId>(nodes_.size());
  if (start < 0 || start >= n || penalty.size() != movable.size()) return std::nullopt;
  std::vector<char> is_target(static_cast<std::size_t>(n), 0);
  bool reachable = false;
  for (NodeId t : targets) {
    if (t < 0 || t >= n || !sameComponent(start, t)) continue;
    is_target[static_cast<std::size_t>(t)] = 1;
    reachable = true;
  }
  if (!reachable || !nodeFreeOf(start, fixed, allow_overlap_with)) return std::nullopt;

  // Movable bodies in collision with a node / an edge (indices into movable), computed once.
  auto nodeBlockers = [&](NodeId v, std::vector<std::size_t>& out) {
    for (std::size_t i = 0; i < movable.size(); ++i) {
      if (!nodeFreeOf(v, movable.subspan(i, 1), allow_overlap_with)) out.push_back(i);
    }
  };
  auto edgeBlockers = [&](EdgeId e, std::vector<std::size_t>& out) {
    for (std::size_t i = 0; i < movable.size(); ++i) {
      if (!edgeFreeOf(e, movable.subspan(i, 1), allow_overlap_with)) out.push_back(i);
    }
  };
  auto cost = [&](const std::vector<std::size_t>& blockers) {
    double c = 0;
    for (auto i : blockers) c += penalty[i];
    return c;
  };

  std::vector<double> g(static_cast<std::size_t>(n), kInf);
  std::vector<NodeId> parent(static_cast<std::size_t>(n), -1);
  std::vector<EdgeId> parent_edge(static_cast<std::size_t>(n), -1);
  std::vector<char> closed(static_cast<std::size_t>(n), 0);
  std::vector<signed char> node_state(static_cast<std::size_t>(n), -1);  // -1 unknown, 0 fixed-blocked, 1 ok
  std::vector<double> node_cost(static_cast<std::size_t>(n), 0.0);
  std::vector<std::size_t> scratch;
  using Item = std::pair<double, NodeId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  g[static_cast<std::size_t>(start)] = 0.0;
  node_state[static_cast<std::size_t>(start)] = 1;
  open.emplace(0.0, start);
  NodeId goal = -1;
  std::uint64_t expansions = 0;
  while (!open.empty()) {
    const auto [gv, v] = open.top();
    open.pop();
    if (closed[static_cast<std::size_t>(v)]) continue;
    closed[static_cast<std::size_t>(v)] = 1;
    if (is_target[static_cast<std::size_t>(v)]) {
      goal = v;
      break;
    }
    if ((++expansions & 63u) == 0 && deadline.expired()) return std::nullopt;
    for (const auto& [w, e] : adjacency_[static_cast<std::size_t>(v)]) {
      if (closed[static_cast<std::size_t>(w)]) continue;
      signed char& state = node_state[static_cast<std::size_t>(w)];
      if (state < 0) {
        state = nodeFreeOf(w, fixed, allow_overlap_with) ? 1 : 0;
        if (state == 1) {
          scratch.clear();
          nodeBlockers(w, scratch);
          node_cost[static_cast<std::size_t>(w)] = cost(scratch);
        }
      }
      if (state == 0 || !edgeFreeOf(e, fixed, allow_overlap_with)) continue;
      scratch.clear();
      edgeBlockers(e, scratch);
      const double gw = gv + edges_[static_cast<std::size_t>(e)].length + cost(scratch) +
                        node_cost[static_cast<std::size_t>(w)];
      if (gw < g[static_cast<std::size_t>(w)]) {
        g[static_cast<std::size_t>(w)] = gw;
        parent[static_cast<std::size_t>(w)] = v;
        parent_edge[static_cast<std::size_t>(w)] = e;
        open.emplace(gw, w);
      }
    }
  }
  if (goal < 0) return std::nullopt;

  std::vector<NodeId> path_nodes;
  std::vector<EdgeId> path_edges;
  traceBack(goal, parent, parent_edge, path_nodes, path_edges);
  BlockedPath out;
  scratch.clear();
  nodeBlockers(start, scratch);
  for (std::size_t i = 0; i < path_edges.size(); ++i) {
    edgeBlockers(path_edges[i], scratch);
    nodeBlockers(path_nodes[i + 1], scratch);
  }
  std::sort(scratch.begin(), scratch.end());
  scratch.erase(std::unique(scratch.begin(), scratch.end()), scratch.end());
  out.blockers = scratch;
  out.path = assemblePath(path_nodes, path_edges);
  return out;
}

}  // namespace asymov::roadmap
