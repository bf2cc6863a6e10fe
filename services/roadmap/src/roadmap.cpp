// Roadmap construction: visibility-PRM growth with useful cycles, node insertion, connectivity.
#include "asymov/roadmap/roadmap.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

// NearestNeighborsGNATNoThreadSafety.h uses std::cout without including <iostream>.
// clang-format off
#include <iostream>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/util/RandomNumbers.h>
// clang-format on

namespace asymov::roadmap {
namespace {

constexpr double kSamePoseEpsilon = 1e-9;
constexpr NodeId kQueryId = -1;
// Static edge checks by clearance: only this fraction of a measured clearance, minus a margin, is
// trusted (FCL's GJK distances are approximate); below kMinClearanceReach the next kDiscreteRun
// poses are checked one by one before the clearance is measured again.
constexpr double kClearanceTrust = 0.9;
constexpr double kClearanceMargin = 0.005;   // m
constexpr double kMinClearanceReach = 0.06;  // m (3 poses at 2 cm)
constexpr int kDiscreteRun = 6;
// The march pays when a clearance query costs at most this many collision checks (primitives: 2-4;
// an OctoMap environment: hundreds, then every pose is checked instead).
constexpr double kMaxClearanceCost = 12.0;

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
      rng_(std::make_unique<ompl::RNG>(
          static_cast<std::uint_fast32_t>(settings.seed ^ (settings.seed >> 32)))) {
  if (!world_) throw std::invalid_argument("Roadmap: null collision world");
  if (body_ < 0 || body_ >= world_->bodyCount()) throw std::invalid_argument("Roadmap: unknown body id");
  if (settings_.connection_radius <= 0.0 || settings_.max_neighbours < 1)
    throw std::invalid_argument("Roadmap: connection_radius must be > 0 and max_neighbours >= 1");
  body_radius_ = boundingRadius(world_->bodyShapes(body_));
  body_radii_.reserve(static_cast<std::size_t>(world_->bodyCount()));
  for (BodyId b = 0; b < world_->bodyCount(); ++b)
    body_radii_.push_back(boundingRadius(world_->bodyShapes(b)));
  clearance_march_ = clearanceIsCheap();
  nn_->setDistanceFunction([this](const NodeId& a, const NodeId& b) {
    const Pose2& pa = a == kQueryId ? query_pose_ : nodes_[static_cast<std::size_t>(a)];
    const Pose2& pb = b == kQueryId ? query_pose_ : nodes_[static_cast<std::size_t>(b)];
    return steering_.distance(pa, pb);
  });
}

Roadmap::~Roadmap() = default;

bool Roadmap::clearanceIsCheap() const {
  // Times both queries on a fixed grid of poses (the roadmap's random stream is not touched). The
  // choice changes only the speed of staticEdgeValid, never its verdict: roadmaps stay reproducible.
  using Clock = std::chrono::steady_clock;
  const auto& b = world_->bounds();
  std::vector<Pose2> poses;
  for (int i = 1; i <= 3; ++i) {
    for (int j = 1; j <= 3; ++j)
      poses.push_back(
          {b.xmin + (b.xmax - b.xmin) * i / 4.0, b.ymin + (b.ymax - b.ymin) * j / 4.0, 0.3 * (i + j)});
  }
  volatile bool sink = false;
  const auto t0 = Clock::now();
  for (const auto& p : poses) sink = sink ^ world_->isStaticValid(body_, p);
  const auto t1 = Clock::now();
  for (const auto& p : poses) sink = sink ^ (world_->staticClearance(body_, p) > 0.0);
  const auto t2 = Clock::now();
  const double valid_ns = std::chrono::duration<double, std::nano>(t1 - t0).count();
  const double clearance_ns = std::chrono::duration<double, std::nano>(t2 - t1).count();
  return clearance_ns <= kMaxClearanceCost * std::max(valid_ns, 1.0);
}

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
  edge_length_.push_back(length);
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

// GNAT picks its pivots with OMPL's process-wide random seed, so among nodes at the same distance
// (lattice corridors, packed placements, mirrored pre-grasp nodes) it may answer any, in any order.
// The answers here are ordered by (distance, id), ties at the k-th place resolved by id: the same in
// every run and every process (a roadmap worker grows what the embedded mode would).
void Roadmap::sortByDistance(const Pose2& q, std::vector<NodeId>& ids) const {
  std::vector<std::pair<double, NodeId>> keyed;
  keyed.reserve(ids.size());
  for (NodeId id : ids) keyed.emplace_back(distanceTo(q, id), id);
  std::sort(keyed.begin(), keyed.end());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = keyed[i].second;
}

std::vector<NodeId> Roadmap::nodesNear(const Pose2& q, double radius) const {
  std::vector<NodeId> out;
  if (nodes_.empty()) return out;
  std::lock_guard lock(nn_mutex_);
  query_pose_ = q;
  nn_->nearestR(kQueryId, radius, out);
  sortByDistance(q, out);
  return out;
}

std::optional<NodeId> Roadmap::nearestNode(const Pose2& q) const {
  auto one = nearestK(q, 1);
  if (one.empty()) return std::nullopt;
  return one.front();
}

std::vector<NodeId> Roadmap::nearestK(const Pose2& q, std::size_t k) const {
  std::vector<NodeId> out;
  if (nodes_.empty() || k == 0) return out;
  std::lock_guard lock(nn_mutex_);
  query_pose_ = q;
  nn_->nearestK(kQueryId, k + 1, out);
  sortByDistance(q, out);
  if (out.size() > k) {
    const double dk = distanceTo(q, out[k - 1]);
    if (distanceTo(q, out[k]) <= dk) {
      // A tie across the k-th place: every node at that distance, then the lowest ids.
      out.clear();
      nn_->nearestR(kQueryId, dk * (1 + 1e-12) + 1e-12, out);
      sortByDistance(q, out);
    }
    out.resize(k);
  }
  return out;
}

double Roadmap::distanceEstimate(NodeId a, NodeId b) const { return steering_.distance(node(a), node(b)); }

double Roadmap::distanceTo(const Pose2& q, NodeId id) const { return steering_.distance(q, node(id)); }

bool Roadmap::staticEdgeValid(const Pose2& a, const Pose2& b) const {
  thread_local std::vector<Pose2> poses;
  poses.clear();
  steering_.interpolate(a, b, poses);
  // Endpoints are known valid. The same verdict as checking every interior pose, found faster:
  const int n = static_cast<int>(poses.size()) - 1;
  if (n <= 1) return true;
  const auto at = [](int i) { return static_cast<std::size_t>(i); };
  // 1. The first levels of the bisection order (as OMPL's DiscreteMotionValidator): most blocked
  //    edges are found after a few checks.
  for (const int i : {n / 2, n / 4, (3 * n) / 4}) {
    if (i > 0 && i < n && !world_->isStaticValid(body_, poses[at(i)])) return false;
  }
  if (!std::isfinite(body_radius_) || !clearance_march_) {  // every pose
    for (int i = 1; i < n; ++i) {
      if (!world_->isStaticValid(body_, poses[at(i)])) return false;
    }
    return true;
  }
  // 2. Clearance march: a pose at clearance c from the static obstacles certifies every later pose
  //    whose every body point moved less than c (|dxy| + body_radius * |dyaw| bounds the motion of
  //    any point of the body; z does not change). Near obstacles (little clearance) poses are checked
  //    one by one, kDiscreteRun at a time, as before.
  int i = 1;
  while (i < n) {
    const Pose2& p = poses[at(i)];
    const double reach = world_->staticClearance(body_, p) * kClearanceTrust - kClearanceMargin;
    if (reach < kMinClearanceReach) {
      for (const int end = std::min(n, i + kDiscreteRun); i < end; ++i) {
        if (!world_->isStaticValid(body_, poses[at(i)])) return false;
      }
      continue;
    }
    if (!world_->insideBounds(body_, p)) return false;
    int j = i + 1;
    for (; j < n; ++j) {
      const Pose2& r = poses[at(j)];
      const double moved = std::hypot(r.x - p.x, r.y - p.y) +
                           body_radius_ * std::fabs(geometry::normalizeAngle(r.yaw - p.yaw));
      if (moved >= reach) break;
      if (!world_->insideBounds(body_, r)) return false;
    }
    i = j;
  }
  return true;
}

IncrementalDijkstra& Roadmap::cycleSearchFrom(NodeId source) {
  for (std::size_t i = 0; i < cycle_searches_used_; ++i) {
    if (cycle_searches_[i].source() == source) return cycle_searches_[i];
  }
  if (cycle_searches_used_ == cycle_searches_.size()) cycle_searches_.emplace_back();
  IncrementalDijkstra& search = cycle_searches_[cycle_searches_used_++];
  search.reset(source, nodes_.size());
  return search;
}

bool Roadmap::closesUsefulCycle(const std::vector<std::pair<NodeId, double>>& accepted, NodeId b,
                                double d_qb) {
  // Through q, b and an accepted neighbour a would be joined by a path of length d(a, q) + d(q, b);
  // that cycle is useful when the graph joins a and b only by a path cycle_factor times longer (or
  // not at all). Nieuwenhuisen & Overmars 2004. One resumable Dijkstra per accepted neighbour a
  // serves every candidate b of the same sample (the graph does not change during a sample).
  for (const auto& [a, d_qa] : accepted) {
    if (d_qa + d_qb < settings_.min_cycle_length) continue;  // too small a loop to matter
    const double threshold = settings_.cycle_factor * (d_qa + d_qb);
    if (cycleSearchFrom(a).distanceWithin(b, threshold, adjacency_, edge_length_) ==
        IncrementalDijkstra::kUnreached)
      return true;
  }
  return false;
}

int Roadmap::extend(int n_nodes, const Deadline& deadline) {
  int added = 0;
  int failures = 0;
  // Bound on the samples drawn (valid or not), so that a body with no free space cannot loop forever.
  const std::uint64_t max_samples = samples_drawn_ +
                                    200ULL * static_cast<std::uint64_t>(std::max(n_nodes, 1)) +
                                    100ULL * static_cast<std::uint64_t>(settings_.max_consecutive_failures);
  const auto k = static_cast<std::size_t>(settings_.max_neighbours);
  while (added < n_nodes && failures < settings_.max_consecutive_failures && samples_drawn_ < max_samples &&
         !deadline.expired()) {
    const Pose2 q = sample();
    if (!world_->isStaticValid(body_, q)) continue;
    std::vector<NodeId> candidates = nearestK(q, k);
    cycle_searches_used_ = 0;  // a new sample: the graph may have grown since the last searches
    std::vector<std::pair<NodeId, double>> accepted;  // (neighbour, edge length)
    std::vector<NodeId> roots;                        // components seen through accepted edges
    bool useful = false;
    bool interrupted = false;
    for (NodeId b : candidates) {
      // One sample's edges can cost seconds (long Reeds-Shepp edges, many neighbours, a fine
      // resolution): the deadline is checked between them too, and a sample cut short is dropped.
      if (deadline.expired()) {
        interrupted = true;
        break;
      }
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
    if (interrupted) break;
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
  // Validity first: a pose far outside the bounds never reaches the steering's distance (OMPL's
  // Reeds-Shepp curves abort on their own precision checks at ~1e9 turning radii).
  if (!world_->isStaticValid(body_, q)) return std::nullopt;
  if (auto nearest = nearestNode(q); nearest && steering_.distance(q, node(*nearest)) < kSamePoseEpsilon)
    return nearest;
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
