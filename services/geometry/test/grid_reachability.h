// A coarse grid search over (x, y, yaw) used by the scene tests to check that a body can or cannot
// get from one place to another (holonomic moves between neighbouring valid cells).
#pragma once

#include <cmath>
#include <deque>
#include <functional>
#include <span>
#include <vector>

#include "asymov/geometry/collision_world.h"

namespace asymov::geometry::testing {

struct GridWindow {
  double xmin, xmax, ymin, ymax;
  double step = 0.1;
  int yaw_steps = 8;
};

// True if some valid cell satisfying `goal` is reachable from the cell nearest to `start`.
inline bool reachable(const CollisionWorld& world, BodyId body, const Pose2& start, const GridWindow& w,
                      std::span<const PlacedBody> others, const std::function<bool(const Pose2&)>& goal) {
  const int nx = static_cast<int>(std::floor((w.xmax - w.xmin) / w.step)) + 1;
  const int ny = static_cast<int>(std::floor((w.ymax - w.ymin) / w.step)) + 1;
  const int nt = w.yaw_steps;
  auto pose = [&](int i, int j, int k) {
    return Pose2{w.xmin + i * w.step, w.ymin + j * w.step, normalizeAngle(2 * M_PI * k / nt)};
  };
  auto index = [&](int i, int j, int k) { return (static_cast<std::size_t>(i) * ny + j) * nt + k; };
  std::vector<signed char> state(static_cast<std::size_t>(nx) * ny * nt,
                                 -1);  // -1 unknown, 0 blocked, 1 seen
  auto valid = [&](int i, int j, int k) {
    signed char& s = state[index(i, j, k)];
    if (s == -1) s = world.isValid(body, pose(i, j, k), others) ? 2 : 0;
    return s == 2;
  };
  const int si = static_cast<int>(std::lround((start.x - w.xmin) / w.step));
  const int sj = static_cast<int>(std::lround((start.y - w.ymin) / w.step));
  const int sk = static_cast<int>(std::lround(normalizeAngle(start.yaw) / (2 * M_PI / nt)) + nt) % nt;
  if (si < 0 || si >= nx || sj < 0 || sj >= ny || !valid(si, sj, sk)) return false;
  std::deque<std::array<int, 3>> queue{{si, sj, sk}};
  state[index(si, sj, sk)] = 1;
  while (!queue.empty()) {
    const auto [i, j, k] = queue.front();
    queue.pop_front();
    if (goal(pose(i, j, k))) return true;
    const int moves[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const auto& m : moves) {
      const int a = i + m[0], b = j + m[1], c = (k + m[2] + nt) % nt;
      if (a < 0 || a >= nx || b < 0 || b >= ny) continue;
      if (!valid(a, b, c)) continue;
      state[index(a, b, c)] = 1;
      queue.push_back({a, b, c});
    }
  }
  return false;
}

}  // namespace asymov::geometry::testing
