// Roadmap construction: visibility-PRM growth with useful cycles, node insertion, connectivity.
#include "asymov/roadmap/roadmap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <unordered_map>

#include <iostream>  // NearestNeighborsGNATNoThreadSafety.h uses std::cout without including it

#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/util/RandomNumbers.h>

namespace asymov::roadmap {
namespace {

constexpr double kSamePoseEpsilon = 1e-9;
constexpr NodeId kQueryId = -1;

// Radius of a circle around the body origin containing the body's footprint (inf if unknown).
double boundingRadius(const std::vector<geometry::Shape>& shapes) {
  double r = 0.0;
  for (const auto& s : shapes) {
    const double centre = std::hypot(s.offset.x, s.offset.y);
    switch (s.kind) {
      case geometry::Shape::Kind::kBox:
        r = std::max(r, centre + 0.5 * std::hypot(s.size_x, s.size_y));
        break;
      case geometry::Shape::Kind::kCylinder:
      case geometry::Shape::Kind::kSphere:
        r = std::max(r, centre + s.size_x);
        break;
      default:
        return std::numeric_limits<double>::infinity();
    }
  }
  return r;
}

}  // namespace

const char* roadmapTypeName(RoadmapType type) { return type == RoadmapType::kTransit ? "TI" : "TA"; }

Roadmap::Roadmap(std::shared_ptr<const geometry::CollisionWorld> world, BodyId body, RoadmapType type,
                 RoadmapSettings settings)
    : world_(std::move(world)),
      body_(body),
      type_(type),
      settings_(settings),
      steering_(settings.steering, settings.turning_radius, settings.resolution),
      body_radius_(0.0),
      nn_(std::make_unique<ompl::NearestNeighborsGNATNoThreadSafety<NodeId>>()),
      rng_(std::make_unique<ompl::RNG>(static_cast<std::uint_fast32_t>(settings.seed ^ (settings.seed >> 32)))) {
  if (!world_) throw std::invalid_argument("Roadmap: null collision world");
  if (body_ < 0 || body_ >= world_->bodyCount()) throw std::invalid_argument("Roadmap: unknown body id");
  if (settings_.connection_radius <= 0.0 || settings_.max_neighbours < 1)
    throw std::invalid_argument("Roadmap: connection_radius must be > 0 and max_neighbours >= 1");
  body_radius_ = boundingRadius(world_->bodyShapes(body_));
  body_radii_.reserve(static_cast<std::size_t>(world_->bodyCount()));
  for (BodyId b = 0; b < world_->bodyCount(); ++b) body_radii_.push_back(boundingRadius(world_->bodyShapes(b)));
  nn_->setDistanceFunction([this](const NodeId& a, const NodeId& b) {
    const Pose2& pa = a == kQueryId ? query_pose_ : nodes_[static_cast<std::size_t>(a)];
    const Pose2& pb = b == kQueryId ? query_pose_ : nodes_[static_cast<std::size_t>(b)];
    return steering_.distance(pa, pb);
  });
}

Roadmap::~Roadmap() = default;

Pose2 Roadmap::sample() {
  const auto& b = world_->bounds();
  ++samples_drawn_;
  const double x = rng_->uniformReal(b.xmin, b.xmax);
  const double y = rng_->uniformReal(b.ymin, b.ymax);
  const double yaw = rng_->uniformReal(-M_PI, M_PI);
  return {x, y, yaw};
}

NodeId Roadmap::insertNode(const Pose2& q) {
  const auto id = static_cast<NodeId>(nodes_.size());
  nodes_.push_back(q);
  adjacency_.emplace_back();
  parent_.push_back(id);
  size_.push_back(1);
  ++components_;
  std::lock_guard lock(nn_mutex_);
  nn_->add(id);
  return id;
}

EdgeId Roadmap::insertEdge(NodeId a, NodeId b, double length) {
  const auto id = static_cast<EdgeId>(edges_.size());
  edges_.push_back({a, b, length});
  adjacency_[static_cast<std::size_t>(a)].emplace_back(b, id);
  adjacency_[static_cast<std::size_t>(b)].emplace_back(a, id);
  unite(a, b);
  return id;
}

NodeId Roadmap::findRoot(NodeId id) const {
  while (parent_[static_cast<std::size_t>(id)] != id) id = parent_[static_cast<std::size_t>(id)];
  return id;
}

void Roadmap::unite(NodeId a, NodeId b) {
  NodeId ra = findRoot(a), rb = findRoot(b);
  if (ra == rb) return;
  if (size_[static_cast<std::size_t>(ra)] < size_[static_cast<std::size_t>(rb)]) std::swap(ra, rb);
  parent_[static_cast<std::size_t>(rb)] = ra;
  size_[static_cast<std::size_t>(ra)] += size_[static_cast<std::size_t>(rb)];
  --components_;
}

bool Roadmap::sameComponent(NodeId a, NodeId b) const {
  if (a < 0 || b < 0 || a >= static_cast<NodeId>(nodes_.size()) || b >= static_cast<NodeId>(nodes_.size()))
    return false;
  return findRoot(a) == findRoot(b);
}

std::vector<NodeId> Roadmap::neighbours(NodeId id) const {
  std::vector<NodeId> out;
  for (const auto& [n, e] : adjacency_.at(static_cast<std::size_t>(id))) out.push_back(n);
  return out;
}

std::vector<NodeId> Roadmap::nodesNear(const Pose2& q, double radius) const {
  std::vector<NodeId> out;
  if (nodes_.empty()) return out;
  std::lock_guard lock(nn_mutex_);
  query_pose_ = q;
  nn_->nearestR(kQueryId, radius, out);
  return out;
}

std::optional<NodeId> Roadmap::nearestNode(const Pose2& q) const {
  if (nodes_.empty()) return std::nullopt;
  std::lock_guard lock(nn_mutex_);
  query_pose_ = q;
  return nn_->nearest(kQueryId);
}

std::vector<NodeId> Roadmap::nearestK(const Pose2& q, std::size_t k) const {
  std::vector<NodeId> out;
  if (nodes_.empty()) return out;
  std::lock_guard lock(nn_mutex_);
  query_pose_ = q;
  nn_->nearestK(kQueryId, k, out);
  return out;
}

double Roadmap::distanceEstimate(NodeId a, NodeId b) const { return steering_.distance(node(a), node(b)); }

bool Roadmap::staticEdgeValid(const Pose2& a, const Pose2& b) const {
  const std::vector<Pose2> poses = steering_.interpolate(a, b);
  // Endpoints are known valid; check the interior coarse-to-fine (bisection order) so that a
  // collision is usually found after few checks (as OMPL's DiscreteMotionValidator does).
  const int n = static_cast<int>(poses.size()) - 1;
  if (n <= 1) return true;
  std::vector<std::pair<int, int>> queue{{0, n}};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const auto [lo, hi] = queue[head];
    if (hi - lo <= 1) continue;
    const int mid = (lo + hi) / 2;
    if (!world_->isStaticValid(body_, poses[static_cast<std::size_t>(mid)])) return false;
    queue.emplace_back(lo, mid);
    queue.emplace_back(mid, hi);
  }
  return true;
}

std::unordered_map<NodeId, double> Roadmap::boundedDistancesFrom(NodeId source, double bound,
                                                                 const std::vector<NodeId>& stop_when_settled) const {
  using Item = std::pair<double, NodeId>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  std::unordered_map<NodeId, double> dist{{source, 0.0}};
  open.emplace(0.0, source);
  std::size_t pending = stop_when_settled.size();
  while (!open.empty()) {
    const auto [d, n] = open.top();
    open.pop();
    if (d > dist[n]) continue;
    // Settled: stop once every node we care about is settled (their distances are final).
    if (std::find(stop_when_settled.begin(), stop_when_settled.end(), n) != stop_when_settled.end() && --pending == 0)
      break;
    for (const auto& [m, e] : adjacency_[static_cast<std::size_t>(n)]) {
      const double nd = d + edges_[static_cast<std::size_t>(e)].length;
      if (nd > bound) continue;
      auto it = dist.find(m);
      if (it == dist.end() || nd < it->second) {
        dist[m] = nd;
        open.emplace(nd, m);
      }
    }
  }
  return dist;
}

bool Roadmap::closesUsefulCycle(const std::vector<std::pair<NodeId, double>>& accepted, NodeId b, double d_qb) const {
  // Through q, b and an accepted neighbour a would be joined by a path of length d(a, q) + d(q, b);
  // that cycle is useful when the graph joins a and b only by a path cycle_factor times longer (or
  // not at all). Nieuwenhuisen & Overmars 2004.
  double longest = 0.0;
  std::vector<NodeId> ends;
  for (const auto& [a, d_qa] : accepted) {
    longest = std::max(longest, d_qa);
    ends.push_back(a);
  }
  const auto dist = boundedDistancesFrom(b, settings_.cycle_factor * (longest + d_qb), ends);
  for (const auto& [a, d_qa] : accepted) {
    if (d_qa + d_qb < settings_.min_cycle_length) continue;  // too small a loop to matter
    auto it = dist.find(a);
    if (it == dist.end() || it->second > settings_.cycle_factor * (d_qa + d_qb)) return true;
  }
  return false;
}

int Roadmap::extend(int n_nodes, const Deadline& deadline) {
  int added = 0;
  int failures = 0;
  // Bound on the samples drawn (valid or not), so that a body with no free space cannot loop forever.
  const std::uint64_t max_samples = samples_drawn_ + 200ULL * static_cast<std::uint64_t>(std::max(n_nodes, 1)) +
                                    100ULL * static_cast<std::uint64_t>(settings_.max_consecutive_failures);
  const auto k = static_cast<std::size_t>(settings_.max_neighbours);
  while (added < n_nodes && failures < settings_.max_consecutive_failures && samples_drawn_ < max_samples &&
         !deadline.expired()) {
    const Pose2 q = sample();
    if (!world_->isStaticValid(body_, q)) continue;
    std::vector<NodeId> candidates = nearestK(q, k);
    std::vector<std::pair<NodeId, double>> accepted;  // (neighbour, edge length)
    std::vector<NodeId> roots;                         // components seen through accepted edges
    bool useful = false;
    for (NodeId b : candidates) {
      const double d = steering_.distance(q, node(b));
      if (d > settings_.connection_radius) continue;
      if (d < kSamePoseEpsilon) {  // duplicate sample
        accepted.clear();
        useful = false;
        roots.clear();
        roots.push_back(-2);  // marks "reject"
        break;
      }
      const NodeId root = findRoot(b);
      const bool new_component = std::find(roots.begin(), roots.end(), root) == roots.end();
      bool want = accepted.empty() || new_component;
      if (!want) want = closesUsefulCycle(accepted, b, d);
      if (!want || !staticEdgeValid(q, node(b))) continue;
      if (!accepted.empty()) useful = true;  // connector (new component) or useful cycle
      accepted.emplace_back(b, d);
      if (new_component) roots.push_back(root);
    }
    const bool duplicate = !roots.empty() && roots.front() == -2;
    if (!duplicate && (accepted.empty() || useful)) {
      // Guard (sees nothing) or connector / cycle node.
      const NodeId id = insertNode(q);
      for (const auto& [b, d] : accepted) insertEdge(id, b, d);
      ++added;
      failures = 0;
    } else {
      ++failures;
    }
  }
  return added;
}

std::optional<NodeId> Roadmap::addNode(const Pose2& q_in) {
  const Pose2 q{q_in.x, q_in.y, geometry::normalizeAngle(q_in.yaw)};
  if (auto nearest = nearestNode(q); nearest && steering_.distance(q, node(*nearest)) < kSamePoseEpsilon)
    return nearest;
  if (!world_->isStaticValid(body_, q)) return std::nullopt;
  const auto k = static_cast<std::size_t>(settings_.max_neighbours);
  std::vector<NodeId> candidates = nearestK(q, k);
  const NodeId id = insertNode(q);
  bool connected = false;
  std::vector<NodeId> far;
  for (NodeId b : candidates) {
    const double d = steering_.distance(q, node(b));
    if (d > settings_.connection_radius) {
      far.push_back(b);
      continue;
    }
    if (staticEdgeValid(q, node(b))) {
      insertEdge(id, b, d);
      connected = true;
    }
  }
  if (!connected) {
    // Nothing visible nearby: link to the nearest visible nodes further away (at most 2 edges).
    int links = 0;
    for (NodeId b : far) {
      if (links >= 2) break;
      if (staticEdgeValid(q, node(b))) {
        insertEdge(id, b, steering_.distance(q, node(b)));
        ++links;
      }
    }
  }
  return id;
}

std::vector<Pose2> Roadmap::edgePoses(EdgeId edge, NodeId from) const {
  const Edge& e = edges_.at(static_cast<std::size_t>(edge));
  // Always interpolate in the edge's canonical direction (the curve that was validated).
  std::vector<Pose2> poses = steering_.interpolate(node(e.a), node(e.b));
  if (from == e.b) std::reverse(poses.begin(), poses.end());
  return poses;
}

std::size_t Roadmap::memoryBytes() const {
  std::size_t bytes = nodes_.capacity() * sizeof(Pose2) + edges_.capacity() * sizeof(Edge) +
                      adjacency_.capacity() * sizeof(adjacency_[0]) + parent_.capacity() * sizeof(NodeId) +
                      size_.capacity() * sizeof(int);
  for (const auto& a : adjacency_) bytes += a.capacity() * sizeof(a[0]);
  // GNAT: roughly one id per point plus per-node pivots/ranges (estimate).
  bytes += nodes_.size() * (sizeof(NodeId) + 8 * sizeof(double));
  return bytes + cache_.memoryBytes();
}

}  // namespace asymov::roadmap
