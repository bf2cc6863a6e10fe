// Roadmap queries: lazy validation of nodes and edges against other bodies (cached) and the
// shortest-path-to-any-target search (A* with Lazy-PRM re-planning, Bohlin & Kavraki 2000).
#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "asymov/roadmap/roadmap.h"

namespace asymov::roadmap {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRadiusMargin = 1e-3;  // keeps the bounding-circle test conservative
constexpr std::size_t kMaxHeuristicTargets = 32;
}  // namespace

bool Roadmap::allowOverlap(BodyId other, std::span<const BodyId> allow_overlap_with) const {
  return std::find(allow_overlap_with.begin(), allow_overlap_with.end(), other) != allow_overlap_with.end();
}

bool Roadmap::poseFreeOf(const Pose2& p, const geometry::PlacedBody& other, bool allow_overlap,
                         QueryStats* stats) const {
  if (other.body == body_) return true;
  const double reach = body_radius_ + body_radii_[static_cast<std::size_t>(other.body)] + kRadiusMargin;
  if (geometry::distance(p, other.pose) > reach) return true;
  if (stats) ++stats->collision_checks;
  return !world_->collide(body_, p, other.body, other.pose, allow_overlap);
}

bool Roadmap::nodeFreeOf(NodeId id, std::span<const geometry::PlacedBody> others,
                         std::span<const BodyId> allow_overlap_with, QueryStats* stats) const {
  const Pose2& p = node(id);
  for (const auto& other : others) {
    if (other.body == body_ || other.body < 0 || other.body >= world_->bodyCount()) continue;
    // Out of reach: cheaper to see than a cache lookup.
    if (geometry::distance(p, other.pose) >
        body_radius_ + body_radii_[static_cast<std::size_t>(other.body)] + kRadiusMargin)
      continue;
    const bool allow = allowOverlap(other.body, allow_overlap_with);
    const CheckKey key = makeCheckKey(-1 - static_cast<std::int64_t>(id), other.body, other.pose, allow);
    bool free;
    if (auto cached = cache_.find(key)) {
      free = *cached;
      if (stats) ++stats->cache_hits;
    } else {
      free = poseFreeOf(p, other, allow, stats);
      cache_.insert(key, free);
    }
    if (!free) return false;
  }
  return true;
}

bool Roadmap::edgeFreeOf(EdgeId edge, std::span<const geometry::PlacedBody> others,
                         std::span<const BodyId> allow_overlap_with, QueryStats* stats) const {
  const Edge& e = edges_.at(static_cast<std::size_t>(edge));
  std::vector<Pose2> poses;  // interpolated on first need
  for (const auto& other : others) {
    if (other.body == body_ || other.body < 0 || other.body >= world_->bodyCount()) continue;
    const bool allow = allowOverlap(other.body, allow_overlap_with);
    // Every point of a curve of length L from a to b is within (|oa| + |ob| - L) / 2 of o at least.
    const double reach = body_radius_ + body_radii_[static_cast<std::size_t>(other.body)] + kRadiusMargin;
    const double lower = 0.5 * (geometry::distance(node(e.a), other.pose) +
                                geometry::distance(node(e.b), other.pose) - e.length);
    if (lower > reach) continue;
    const CheckKey key = makeCheckKey(edge, other.body, other.pose, allow);
    bool free = true;
    if (auto cached = cache_.find(key)) {
      free = *cached;
      if (stats) ++stats->cache_hits;
    } else {
      if (poses.empty()) poses = steering_.interpolate(node(e.a), node(e.b));
      for (const Pose2& p : poses) {
        if (!poseFreeOf(p, other, allow, stats)) {
          free = false;
          break;
        }
      }
      cache_.insert(key, free);
    }
    if (!free) return false;
  }
  return true;
}

bool Roadmap::curveValid(const Pose2& a, const Pose2& b, std::span<const geometry::PlacedBody> others,
                         std::span<const BodyId> allow_overlap_with, QueryStats* stats) const {
  // Static part: the endpoints, then the interior by clearance (staticEdgeValid, same verdict as
  // checking every pose); then every pose against the other bodies.
  if (!world_->isStaticValid(body_, a) || !world_->isStaticValid(body_, b) || !staticEdgeValid(a, b))
    return false;
  if (others.empty()) return true;
  const std::vector<Pose2> poses = steering_.interpolate(a, b);
  for (const Pose2& p : poses) {
    for (const auto& other : others) {
      if (other.body < 0 || other.body >= world_->bodyCount()) continue;
      if (!poseFreeOf(p, other, allowOverlap(other.body, allow_overlap_with), stats)) return false;
    }
  }
  return true;
}

std::optional<Path> Roadmap::shortestPathToAny(NodeId start, std::span<const NodeId> targets,
                                               std::span<const geometry::PlacedBody> others,
                                               const Deadline& deadline, QueryStats* stats,
                                               std::span<const BodyId> allow_overlap_with) const {
  const auto n = static_cast<NodeId>(nodes_.size());
  if (start < 0 || start >= n) return std::nullopt;
  std::vector<char> is_target(static_cast<std::size_t>(n), 0);
  std::vector<NodeId> heuristic_targets;
  bool reachable = false;
  for (NodeId t : targets) {
    if (t < 0 || t >= n || is_target[static_cast<std::size_t>(t)]) continue;
    if (!sameComponent(start, t)) continue;  // statically unreachable
    is_target[static_cast<std::size_t>(t)] = 1;
    heuristic_targets.push_back(t);
    reachable = true;
  }
  if (!reachable) return std::nullopt;
  if (heuristic_targets.size() > kMaxHeuristicTargets) heuristic_targets.clear();  // Dijkstra instead
  if (!nodeFreeOf(start, others, allow_overlap_with, stats)) {
    if (stats) ++stats->nodes_rejected;
    return std::nullopt;
  }

  std::vector<char> blocked_node(static_cast<std::size_t>(n), 0);
  std::vector<char> blocked_edge(edges_.size(), 0);
  std::vector<char> node_ok(static_cast<std::size_t>(n), 0);  // validated against others this query
  std::vector<char> edge_ok(edges_.size(), 0);
  node_ok[static_cast<std::size_t>(start)] = 1;
  std::vector<double> h(static_cast<std::size_t>(n), -1.0);
  auto heuristic = [&](NodeId v) {
    double& hv = h[static_cast<std::size_t>(v)];
    if (hv < 0.0) {
      hv = heuristic_targets.empty() ? 0.0 : kInf;
      for (NodeId t : heuristic_targets) hv = std::min(hv, distanceEstimate(v, t));
    }
    return hv;
  };

  std::vector<double> g(static_cast<std::size_t>(n));
  std::vector<NodeId> parent(static_cast<std::size_t>(n));
  std::vector<EdgeId> parent_edge(static_cast<std::size_t>(n));
  std::vector<char> closed(static_cast<std::size_t>(n));
  using Item = std::pair<double, NodeId>;
  std::uint64_t expansions = 0;
  while (true) {
    if (deadline.expired()) {
      if (stats) stats->deadline_hit = true;
      return std::nullopt;
    }
    // A* over the edges not known to be blocked.
    std::fill(g.begin(), g.end(), kInf);
    std::fill(closed.begin(), closed.end(), 0);
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    g[static_cast<std::size_t>(start)] = 0.0;
    parent[static_cast<std::size_t>(start)] = -1;
    parent_edge[static_cast<std::size_t>(start)] = -1;
    open.emplace(heuristic(start), start);
    NodeId goal = -1;
    while (!open.empty()) {
      const NodeId v = open.top().second;
      open.pop();
      if (closed[static_cast<std::size_t>(v)]) continue;
      closed[static_cast<std::size_t>(v)] = 1;
      if (is_target[static_cast<std::size_t>(v)] && !blocked_node[static_cast<std::size_t>(v)]) {
        goal = v;
        break;
      }
      if ((++expansions & 255u) == 0 && deadline.expired()) {
        if (stats) stats->deadline_hit = true;
        return std::nullopt;
      }
      const double gv = g[static_cast<std::size_t>(v)];
      for (const auto& [w, e] : adjacency_[static_cast<std::size_t>(v)]) {
        if (blocked_edge[static_cast<std::size_t>(e)] || blocked_node[static_cast<std::size_t>(w)] ||
            closed[static_cast<std::size_t>(w)])
          continue;
        const double gw = gv + edges_[static_cast<std::size_t>(e)].length;
        if (gw < g[static_cast<std::size_t>(w)]) {
          g[static_cast<std::size_t>(w)] = gw;
          parent[static_cast<std::size_t>(w)] = v;
          parent_edge[static_cast<std::size_t>(w)] = e;
          open.emplace(gw + heuristic(w), w);
        }
      }
    }
    if (goal < 0) return std::nullopt;

    // Extract the path and validate it lazily against the other bodies, from the start on.
    std::vector<NodeId> path_nodes;
    std::vector<EdgeId> path_edges;
    traceBack(goal, parent, parent_edge, path_nodes, path_edges);
    bool valid = true;
    for (std::size_t i = 0; i < path_edges.size() && valid; ++i) {
      const NodeId v = path_nodes[i + 1];
      const EdgeId e = path_edges[i];
      if (!node_ok[static_cast<std::size_t>(v)]) {
        if (!nodeFreeOf(v, others, allow_overlap_with, stats)) {
          blocked_node[static_cast<std::size_t>(v)] = 1;
          if (stats) ++stats->nodes_rejected;
          valid = false;
          break;
        }
        node_ok[static_cast<std::size_t>(v)] = 1;
      }
      if (!edge_ok[static_cast<std::size_t>(e)]) {
        if (!edgeFreeOf(e, others, allow_overlap_with, stats)) {
          blocked_edge[static_cast<std::size_t>(e)] = 1;
          if (stats) ++stats->edges_rejected;
          valid = false;
          break;
        }
        edge_ok[static_cast<std::size_t>(e)] = 1;
      }
    }
    if (!valid) continue;

    return assemblePath(path_nodes, path_edges);
  }
}

void Roadmap::traceBack(NodeId goal, const std::vector<NodeId>& parent,
                        const std::vector<EdgeId>& parent_edge, std::vector<NodeId>& path_nodes,
                        std::vector<EdgeId>& path_edges) {
  path_nodes.clear();
  path_edges.clear();
  for (NodeId v = goal; v != -1; v = parent[static_cast<std::size_t>(v)]) {
    path_nodes.push_back(v);
    if (parent_edge[static_cast<std::size_t>(v)] >= 0)
      path_edges.push_back(parent_edge[static_cast<std::size_t>(v)]);
  }
  std::reverse(path_nodes.begin(), path_nodes.end());
  std::reverse(path_edges.begin(), path_edges.end());
}

Path Roadmap::assemblePath(const std::vector<NodeId>& path_nodes,
                           const std::vector<EdgeId>& path_edges) const {
  Path path;
  path.nodes = path_nodes;
  if (path_nodes.empty()) return path;
  path.waypoints.push_back(node(path_nodes.front()));
  for (std::size_t i = 0; i < path_edges.size(); ++i) {
    const std::vector<Pose2> poses = edgePoses(path_edges[i], path_nodes[i]);
    path.waypoints.insert(path.waypoints.end(), poses.begin() + 1, poses.end());
    path.length += edges_[static_cast<std::size_t>(path_edges[i])].length;
  }
  return path;
}

}  // namespace asymov::roadmap
