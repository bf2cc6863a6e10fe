// Roadmap::addRemovalCorridor: minimum constraint removal on a lattice (Hauser, "The minimum
// constraint removal problem with three robotics applications", IJRR 2014), used to give a sparse
// roadmap the straight corridor through a wall of movable bodies.
#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

#include "asymov/roadmap/roadmap.h"

namespace asymov::roadmap {

namespace {
constexpr int kHeadings = 8;
constexpr double kMinResolution = 0.25;     // m
constexpr std::size_t kMaxStates = 200000;  // lattice size cap (coarser cells beyond)
constexpr std::size_t kMaxMovables = 64;    // one bit per movable body in a state's mask
constexpr std::size_t kInsertEvery = 4;     // lattice steps between inserted roadmap nodes (~1 m)
}  // namespace

Roadmap::RemovalCorridor Roadmap::addRemovalCorridor(NodeId start, std::span<const NodeId> targets,
                                                     std::span<const geometry::PlacedBody> fixed,
                                                     std::span<const geometry::PlacedBody> movable,
                                                     std::span<const double> penalty,
                                                     const Deadline& deadline,
                                                     std::span<const BodyId> allow_overlap_with) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const auto n = static_cast<NodeId>(nodes_.size());
  if (start < 0 || start >= n || targets.empty() || movable.size() > kMaxMovables ||
      penalty.size() != movable.size())
    return {};
  const geometry::Bounds2& b = world_->bounds();
  const double area = (b.xmax - b.xmin) * (b.ymax - b.ymin);
  const double res = std::max(kMinResolution, std::sqrt(area * kHeadings / static_cast<double>(kMaxStates)));
  const int nx = std::max(1, static_cast<int>(std::floor((b.xmax - b.xmin) / res)) + 1);
  const int ny = std::max(1, static_cast<int>(std::floor((b.ymax - b.ymin) / res)) + 1);
  const std::size_t states = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) * kHeadings;
  const double yaw_step = 2 * std::numbers::pi / kHeadings;
  auto index = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i)) *
               kHeadings +
           static_cast<std::size_t>(k);
  };
  auto poseOf = [&](std::size_t s) {
    const int k = static_cast<int>(s % kHeadings);
    const std::size_t cell = s / kHeadings;
    const int i = static_cast<int>(cell % static_cast<std::size_t>(nx)),
              j = static_cast<int>(cell / static_cast<std::size_t>(nx));
    return Pose2{b.xmin + i * res, b.ymin + j * res, geometry::normalizeAngle(k * yaw_step)};
  };
  auto quantise = [&](const Pose2& p) {
    const int i = std::clamp(static_cast<int>(std::lround((p.x - b.xmin) / res)), 0, nx - 1);
    const int j = std::clamp(static_cast<int>(std::lround((p.y - b.ymin) / res)), 0, ny - 1);
    int k = static_cast<int>(std::lround(geometry::normalizeAngle(p.yaw) / yaw_step));
    k = ((k % kHeadings) + kHeadings) % kHeadings;
    return index(i, j, k);
  };
  // Per state: -1 unknown, 0 invalid (static or fixed), 1 valid; mask = movables it collides with.
  std::vector<signed char> valid(states, -1);
  std::vector<std::uint64_t> mask(states, 0);
  auto check = [&](std::size_t s) {
    if (valid[s] >= 0) return valid[s] == 1;
    const Pose2 p = poseOf(s);
    bool ok = world_->isStaticValid(body_, p);
    for (std::size_t f = 0; ok && f < fixed.size(); ++f)
      ok = poseFreeOf(p, fixed[f], allowOverlap(fixed[f].body, allow_overlap_with), nullptr);
    std::uint64_t m = 0;
    for (std::size_t i = 0; ok && i < movable.size(); ++i) {
      if (!poseFreeOf(p, movable[i], allowOverlap(movable[i].body, allow_overlap_with), nullptr))
        m |= 1ULL << i;
    }
    valid[s] = ok ? 1 : 0;
    mask[s] = m;
    return ok;
  };
  auto entered = [&](std::uint64_t from, std::uint64_t to) {
    double c = 0;
    for (std::uint64_t bits = to & ~from; bits != 0; bits &= bits - 1)
      c += penalty[static_cast<std::size_t>(std::countr_zero(bits))];
    return c;
  };

  std::vector<Pose2> goals;
  for (NodeId t : targets) {
    if (t >= 0 && t < n) goals.push_back(node(t));
  }
  auto heuristic = [&](const Pose2& p) {
    double h = kInf;
    for (const auto& g : goals) h = std::min(h, std::hypot(p.x - g.x, p.y - g.y));
    return std::max(0.0, h - res);
  };
  auto isGoal = [&](const Pose2& p) {
    for (const auto& g : goals) {
      if (std::abs(p.x - g.x) <= res && std::abs(p.y - g.y) <= res &&
          geometry::angleDistance(p, g) <= yaw_step * 0.51)
        return true;
    }
    return false;
  };

  const std::size_t s0 = quantise(node(start));
  std::vector<double> g(states, kInf);
  std::vector<std::size_t> parent(states, states);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  valid[s0] = 1;  // not checked: the start may touch what it is about to leave (forks under a pallet)
  mask[s0] = 0;
  g[s0] = 0;
  open.emplace(heuristic(poseOf(s0)), s0);
  const double rotate_cost = 0.5 * yaw_step;  // OMPL SE(2) metric weight of yaw
  std::size_t goal = states;
  std::uint64_t expansions = 0;
  while (!open.empty()) {
    // A plain variable, not a binding: the lambdas below capture it (clang 14 cannot capture bindings).
    const double f = open.top().first;
    const std::size_t s = open.top().second;
    open.pop();
    const Pose2 p = poseOf(s);
    if (f > g[s] + heuristic(p) + 1e-9) continue;  // stale entry
    if (isGoal(p)) {
      goal = s;
      break;
    }
    if ((++expansions & 255u) == 0 && deadline.expired()) return {};
    const int k = static_cast<int>(s % kHeadings);
    const std::size_t cell = s / kHeadings;
    const int i = static_cast<int>(cell % static_cast<std::size_t>(nx)),
              j = static_cast<int>(cell / static_cast<std::size_t>(nx));
    auto relax = [&](std::size_t t, double step) {
      if (!check(t)) return;
      const double gt = g[s] + step + entered(mask[s], mask[t]);
      if (gt < g[t]) {
        g[t] = gt;
        parent[t] = s;
        open.emplace(gt + heuristic(poseOf(t)), t);
      }
    };
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        if ((di == 0 && dj == 0) || i + di < 0 || i + di >= nx || j + dj < 0 || j + dj >= ny) continue;
        relax(index(i + di, j + dj, k), res * std::hypot(di, dj));
      }
    }
    relax(index(i, j, (k + 1) % kHeadings), rotate_cost);
    relax(index(i, j, (k + kHeadings - 1) % kHeadings), rotate_cost);
  }
  if (goal == states) return {};
  std::vector<std::size_t> chain;
  for (std::size_t s = goal; s != states; s = parent[s]) chain.push_back(s);
  std::reverse(chain.begin(), chain.end());
  // Insert every kInsertEvery-th pose, and every pose where the heading changes (a turn on the spot).
  RemovalCorridor out;
  std::uint64_t entered_bodies = 0;
  const std::size_t before = nodes_.size();
  for (std::size_t c = 1; c < chain.size(); ++c) {
    entered_bodies |= mask[chain[c]];
    const bool turn = chain[c] % kHeadings != chain[c - 1] % kHeadings;
    if (c % kInsertEvery != 0 && !turn && c + 1 != chain.size()) continue;
    addNode(poseOf(chain[c]));
  }
  out.inserted = static_cast<int>(nodes_.size() - before);
  out.blockers = std::popcount(entered_bodies);
  return out;
}

}  // namespace asymov::roadmap
