// Roadmap: one multi-query roadmap of aSyMov's geometric level (Gravot, Cambon & Alami, §2.1) for one
// body — a robot alone (transit roadmap TI) or a robot composed with a carried object (transfer
// roadmap TA). Built visibility-PRM style (Siméon, Laumond & Nissoux 2000: guards and connectors)
// extended with "useful cycles" (Nieuwenhuisen & Overmars 2004): a graph WITH cycles, so that one
// edge blocked by another body does not cut a whole component (the paper's conclusion).
// Nodes and edges are valid against the STATIC environment only; other bodies (robots, objects at
// their current configurations) are checked lazily at query time (Lazy PRM, Bohlin & Kavraki 2000)
// with a thread-safe cache keyed by (edge, body, quantised body pose).
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/pose2.h"
#include "asymov/roadmap/check_cache.h"
#include "asymov/roadmap/incremental_dijkstra.h"
#include "asymov/roadmap/steering_space.h"

namespace ompl {
class RNG;
template <typename T>
class NearestNeighborsGNATNoThreadSafety;
}  // namespace ompl

namespace asymov::roadmap {

using geometry::BodyId;
using geometry::Pose2;
using NodeId = int;
using EdgeId = int;

enum class RoadmapType { kTransit /*TI*/, kTransfer /*TA*/ };
const char* roadmapTypeName(RoadmapType type);  // "TI" / "TA"

struct RoadmapSettings {
  std::uint64_t seed = 1;
  geometry::Steering steering = geometry::Steering::kHolonomic;
  double turning_radius = 1.0;     // m (Reeds–Shepp only)
  double resolution = 0.02;        // m: edges checked every 2 cm (and <= 1 degree of yaw)
  double connection_radius = 3.0;  // steering distance within which nodes are connected
  int max_neighbours = 12;         // candidates tried per new node
  // A sample that sees only one component is kept when it closes a "useful cycle": an edge (q, b) is
  // added when, for an earlier neighbour a of q, the graph joins a and b only by a path longer than
  // cycle_factor * (d(a, q) + d(q, b)). Large = pure visibility PRM (guards and connectors, a
  // forest). Measured in a 10 x 10 room: >= 2 saturates (~160 nodes, cycle rank ~170); <= 1.75
  // keeps accepting ~20-40 % of the samples (dense, PRM-like, bounded only by extend's n_nodes).
  double cycle_factor = 2.0;
  // Only loops through q of at least this length (d(a, q) + d(q, b)) count as useful cycles: the
  // graph is not densified at scales where another body blocks both ways anyway.
  double min_cycle_length = 1.0;
  // extend() stops early once this many statically valid samples in a row were rejected (the
  // visibility-PRM coverage criterion: the free space is covered to about 1 - 1/M).
  int max_consecutive_failures = 300;
};

struct Path {
  std::vector<NodeId> nodes;     // roadmap nodes visited (after shortcut: those that remain)
  std::vector<Pose2> waypoints;  // densely interpolated: <= resolution and <= 1 degree apart
  double length = 0;             // sum of the steering lengths
};

struct QueryStats {
  std::uint64_t collision_checks = 0;  // narrow-phase body/body checks done by this query
  int edges_rejected = 0;              // edges found blocked by `others` (lazy re-planning rounds)
  int nodes_rejected = 0;              // nodes found in collision with `others`
  int cache_hits = 0;                  // edge/node checks answered from the cache
  bool deadline_hit = false;           // the query gave up because the deadline expired
};

class Roadmap {
 public:
  Roadmap(std::shared_ptr<const geometry::CollisionWorld> world, BodyId body, RoadmapType type,
          RoadmapSettings settings);
  ~Roadmap();
  Roadmap(const Roadmap&) = delete;
  Roadmap& operator=(const Roadmap&) = delete;

  // Learning: draws samples until n_nodes nodes were added, the deadline expires, or the coverage
  // criterion (max_consecutive_failures) is met. Reproducible for a given seed and call sequence.
  // Returns the number of nodes added.
  int extend(int n_nodes, const Deadline& deadline);
  // Inserts a configuration (if statically valid) and connects it to every neighbour it sees within
  // connection_radius (or, if none, to the nearest visible nodes further away). Returns the existing
  // node if one is at the same pose; nullopt if q is statically invalid.
  std::optional<NodeId> addNode(const Pose2& q);

  std::size_t numNodes() const { return nodes_.size(); }
  std::size_t numEdges() const { return edges_.size(); }
  int numComponents() const { return components_; }
  const Pose2& node(NodeId id) const { return nodes_.at(static_cast<std::size_t>(id)); }
  std::vector<NodeId> neighbours(NodeId id) const;
  bool sameComponent(NodeId a, NodeId b) const;  // static connectivity
  // Nodes within `radius` (steering distance) of q, nearest first.
  std::vector<NodeId> nodesNear(const Pose2& q, double radius) const;
  std::optional<NodeId> nearestNode(const Pose2& q) const;
  // The k nearest nodes of q (steering distance), nearest first.
  std::vector<NodeId> nearestK(const Pose2& q, std::size_t k) const;

  // Shortest path (A* on the graph, edge cost = steering length, heuristic = steering distance to
  // the nearest target) from `start` to ANY node of `targets`, valid against `others` (bodies at
  // poses, checked lazily along each edge at every waypoint); nullopt if none (or the deadline
  // expired: stats->deadline_hit). Bodies in `allow_overlap_with` may overlap this body's grasp
  // overlap parts (forks under a pallet). Read-only: may run concurrently with other queries.
  std::optional<Path> shortestPathToAny(NodeId start, std::span<const NodeId> targets,
                                        std::span<const geometry::PlacedBody> others,
                                        const Deadline& deadline, QueryStats* stats = nullptr,
                                        std::span<const BodyId> allow_overlap_with = {}) const;
  // Where is the way blocked, and by what? The path from `start` to any of `targets` that is valid
  // against `fixed` (hard) and crosses the fewest of `movable`: edge cost = steering length +
  // penalty[i] for every movable body i the edge (or its end node) collides with. `blockers` are the
  // indices (into movable) of the bodies the path crosses — a NAMO-style minimal set of bodies to
  // move (the wall of crates: one row, not every crate touching the shortest path). Dijkstra, every
  // edge checked on relaxation (cached like edgeFreeOf). nullopt: no path even through the movables.
  struct BlockedPath {
    Path path;
    std::vector<std::size_t> blockers;
  };
  std::optional<BlockedPath> fewestBlockersPath(NodeId start, std::span<const NodeId> targets,
                                                std::span<const geometry::PlacedBody> fixed,
                                                std::span<const geometry::PlacedBody> movable,
                                                std::span<const double> penalty, const Deadline& deadline,
                                                std::span<const BodyId> allow_overlap_with = {}) const;
  // Minimum constraint removal on a lattice (after Hauser 2013): a sparse roadmap of an open room
  // crosses a wall of movable crates only diagonally, through more crates than need to go. This
  // searches a lattice (x, y at ~0.25 m, 8 headings; holonomic moves) from `start` to any of
  // `targets` for the path that enters the fewest movable bodies (penalty[i] each; `fixed` are
  // hard), and inserts its poses (every ~1 m, and at turns) as roadmap nodes, so that fewestBlockersPath —
  // and, once the blockers are gone, shortestPathToAny — can take the straight corridor. Returns the nodes
  // inserted (0: no lattice path, more than 64 movables, or the deadline) and how many movables the lattice
  // path enters (0: the way is free, the roadmap only lacked the nodes).
  struct RemovalCorridor {
    int inserted = 0;
    int blockers = 0;
  };
  RemovalCorridor addRemovalCorridor(NodeId start, std::span<const NodeId> targets,
                                     std::span<const geometry::PlacedBody> fixed,
                                     std::span<const geometry::PlacedBody> movable,
                                     std::span<const double> penalty, const Deadline& deadline,
                                     std::span<const BodyId> allow_overlap_with = {});
  // Steering distance between two nodes (admissible A* heuristic).
  double distanceEstimate(NodeId a, NodeId b) const;
  double distanceTo(const Pose2& q, NodeId id) const;  // the metric of the nearest-neighbour queries
  // Is the pose free against `others` (static validity is NOT re-checked)? Cached per node.
  bool nodeFreeOf(NodeId id, std::span<const geometry::PlacedBody> others,
                  std::span<const BodyId> allow_overlap_with = {}, QueryStats* stats = nullptr) const;
  // Is the edge between two adjacent nodes free against `others`? Cached per (edge, body, pose).
  bool edgeFreeOf(EdgeId edge, std::span<const geometry::PlacedBody> others,
                  std::span<const BodyId> allow_overlap_with = {}, QueryStats* stats = nullptr) const;
  // Is the steering curve from a to b valid against the static environment and `others`?
  // (Used by shortcut; not cached.)
  bool curveValid(const Pose2& a, const Pose2& b, std::span<const geometry::PlacedBody> others,
                  std::span<const BodyId> allow_overlap_with = {}, QueryStats* stats = nullptr) const;

  BodyId body() const { return body_; }
  RoadmapType type() const { return type_; }
  const RoadmapSettings& settings() const { return settings_; }
  const SteeringSpace& steering() const { return steering_; }
  const geometry::CollisionWorld& world() const { return *world_; }
  struct Edge {
    NodeId a, b;
    double length;
  };
  const std::vector<Edge>& edges() const { return edges_; }
  // Poses along an edge from node `from` (one of its ends) to the other end.
  std::vector<Pose2> edgePoses(EdgeId edge, NodeId from) const;
  // Approximate heap memory held by the graph, nearest-neighbour structure and caches (bytes).
  std::size_t memoryBytes() const;
  std::uint64_t samplesDrawn() const { return samples_drawn_; }
  std::size_t cacheSize() const { return cache_.size(); }

  // Persistence, keyed by hash(scene geometry, body shapes, roadmap type, settings). Atomic write.
  Status save(const std::string& path) const;
  // Stale (another scene/body/type/settings) -> FAILED_PRECONDITION, corrupt/truncated -> DATA_LOSS,
  // unreadable -> NOT_FOUND; a bad file is never trusted.
  static StatusOr<std::unique_ptr<Roadmap>> load(const std::string& path,
                                                 std::shared_ptr<const geometry::CollisionWorld> world,
                                                 BodyId body, RoadmapType type, RoadmapSettings settings);
  // The persistence key of this roadmap.
  std::uint64_t persistenceKey() const;

 private:
  // The nodes and edges from a search's root to `goal`, following parent links (root first).
  static void traceBack(NodeId goal, const std::vector<NodeId>& parent,
                        const std::vector<EdgeId>& parent_edge, std::vector<NodeId>& path_nodes,
                        std::vector<EdgeId>& path_edges);
  // The path through path_nodes (start first) along path_edges, with dense waypoints and length.
  Path assemblePath(const std::vector<NodeId>& path_nodes, const std::vector<EdgeId>& path_edges) const;
  NodeId insertNode(const Pose2& q);
  EdgeId insertEdge(NodeId a, NodeId b, double length);
  bool staticEdgeValid(const Pose2& a, const Pose2& b) const;
  // Is a static clearance query cheap enough (vs a collision check) for staticEdgeValid's march?
  bool clearanceIsCheap() const;
  void sortByDistance(const Pose2& q, std::vector<NodeId>& ids) const;  // by (distance to q, id)
  NodeId findRoot(NodeId id) const;
  void unite(NodeId a, NodeId b);
  // Would an edge (q, b) close a useful cycle with one of q's accepted edges (neighbour, length)?
  // Uses the per-sample searches below (extend is single-writer, like every mutation of the graph).
  bool closesUsefulCycle(const std::vector<std::pair<NodeId, double>>& accepted, NodeId b, double d_qb);
  // The search from `source` of the current sample (started on first use).
  IncrementalDijkstra& cycleSearchFrom(NodeId source);
  Pose2 sample();
  bool poseFreeOf(const Pose2& p, const geometry::PlacedBody& other, bool allow_overlap,
                  QueryStats* stats) const;
  bool allowOverlap(BodyId other, std::span<const BodyId> allow_overlap_with) const;

  std::shared_ptr<const geometry::CollisionWorld> world_;
  BodyId body_;
  RoadmapType type_;
  RoadmapSettings settings_;
  SteeringSpace steering_;
  double body_radius_;              // bounding radius of the body in the plane (inf if unknown shapes)
  std::vector<double> body_radii_;  // same for every body of the world (others)
  std::vector<Pose2> nodes_;
  std::vector<std::vector<std::pair<NodeId, EdgeId>>> adjacency_;
  std::vector<Edge> edges_;
  std::vector<NodeId> parent_;  // union-find (union by size, no path compression: const finds)
  std::vector<int> size_;
  int components_ = 0;
  std::unique_ptr<ompl::NearestNeighborsGNATNoThreadSafety<NodeId>> nn_;
  mutable std::mutex nn_mutex_;  // GNAT queries use mutable scratch
  mutable Pose2 query_pose_;     // the pose of id -1 during a nearest-neighbour query (under nn_mutex_)
  std::unique_ptr<ompl::RNG> rng_;
  std::uint64_t samples_drawn_ = 0;
  mutable CheckCache cache_;
  bool clearance_march_ = true;      // staticEdgeValid certifies runs of poses by clearance
  std::vector<double> edge_length_;  // edges_[e].length, flat for the graph searches
  // closesUsefulCycle's searches of the current sample, one per accepted neighbour (pool reused).
  std::vector<IncrementalDijkstra> cycle_searches_;
  std::size_t cycle_searches_used_ = 0;
};

}  // namespace asymov::roadmap
