// Family clutter: one 10 x 10 m room, P goal boxes each to bring into its own 2 x 2 corner cell, and
// B clutter boxes: some stand in a goal cell (blockers: they must be moved out first), some right next
// to a goal box, the rest anywhere. Robots F1/F2 alternating at random free placements.
//
// Solvable by construction: every box (0.8 x 0.8 x 0.5) can be grasped by every robot from both
// ends and moved; footprints are sampled 0.5 m apart and 0.3 m from the walls, so a box whose grasp
// sides are closed is freed by moving its neighbours, which are movable in turn; at most 11 boxes
// cover under 8 % of the 100 m^2 floor, so there is room to park every blocker outside the goal
// cells; goal cells hold nothing but blockers at the start, and no robot starts in one.
#include <algorithm>

#include "family_geometry.h"

namespace asymov::coordinator::family {
namespace {

constexpr double kSide = 10.0;
constexpr double kCell = 2.0;
constexpr double kGap = 0.5;

}  // namespace

StatusOr<FamilyScene> makeClutter(int boxes, int payloads, int robots, Random& rng) {
  FamilyScene s;
  const Box2 room{0, kSide, 0, kSide};
  s.enclose(room);
  std::vector<std::pair<double, double>> corners = {
      {1.5, 1.5}, {kSide - 1.5, 1.5}, {1.5, kSide - 1.5}, {kSide - 1.5, kSide - 1.5}};
  for (std::size_t i = corners.size(); i > 1; --i)
    std::swap(corners[i - 1], corners[static_cast<std::size_t>(rng.below(static_cast<int>(i)))]);
  std::vector<Box2> taken;
  int blockers = 0;
  for (int j = 0; j < payloads; ++j) {
    const auto [cx, cy] = corners[static_cast<std::size_t>(j)];
    const std::string region = std::string("goal-g") + std::to_string(j + 1);
    s.regions.push_back({region, squareAt(cx, cy, kCell)});
    s.goals.emplace_back(std::string("g") + std::to_string(j + 1), region);
    taken.push_back(squareAt(cx, cy, kCell));
    if (blockers < boxes && rng.coin()) {
      ++blockers;
      s.objects.push_back(
          {std::string("k") + std::to_string(blockers), cx, cy, rng.below(4), kBoxSize, kBoxSize, 0.5});
    }
  }
  Sampler sampler(rng, taken);
  for (int i = 0; i < robots; ++i) {
    const Forklift* f = i % 2 == 0 ? &kF1 : &kF2;
    double x = 0, y = 0;
    int q = 0;
    if (!sampler.sample(
            room, kGap, [&](double px, double py, int pq) { return forkliftFootprint(*f, px, py, pq); }, x, y,
            q))
      return invalidArgument(std::string("bench-gen: clutter: no free placement for robot ") +
                             std::to_string(i + 1));
    s.robots.push_back({std::string("r") + std::to_string(i + 1), f, x, y, q});
  }
  auto square = [](double px, double py, int) { return squareAt(px, py, kBoxSize); };
  std::vector<std::pair<double, double>> goal_boxes;
  for (int j = 0; j < payloads; ++j) {
    double x = 0, y = 0;
    int q = 0;
    if (!sampler.sample(room, kGap, square, x, y, q))
      return invalidArgument(std::string("bench-gen: clutter: no free placement for box g") +
                             std::to_string(j + 1));
    s.objects.push_back({std::string("g") + std::to_string(j + 1), x, y, q, kBoxSize, kBoxSize, 0.5});
    goal_boxes.emplace_back(x, y);
  }
  for (int k = blockers; k < boxes; ++k) {
    Box2 area = room;
    if (rng.coin()) {  // next to a goal box: in its way
      const auto [gx, gy] = goal_boxes[static_cast<std::size_t>(rng.below(payloads))];
      area = {std::max(0.0, gx - 1.8), std::min(kSide, gx + 1.8), std::max(0.0, gy - 1.8),
              std::min(kSide, gy + 1.8)};
    }
    double x = 0, y = 0;
    int q = 0;
    if (!sampler.sample(area, kGap, square, x, y, q) && !sampler.sample(room, kGap, square, x, y, q))
      return invalidArgument(std::string("bench-gen: clutter: no free placement for box k") +
                             std::to_string(k + 1));
    s.objects.push_back({std::string("k") + std::to_string(k + 1), x, y, q, kBoxSize, kBoxSize, 0.5});
  }
  s.name = std::string("clutter-b") + std::to_string(boxes) + "-p" + std::to_string(payloads) + "-n" +
           std::to_string(robots);
  s.comment = std::string("clutter: a 10 x 10 room, ") + std::to_string(payloads) +
              " goal box(es) g* to corner cells, " + std::to_string(boxes) + " clutter box(es) k* (" +
              std::to_string(blockers) + " standing in goal cells), " + std::to_string(robots) +
              " robot(s).\nSolvable: every box is movable by every robot and the floor is mostly free.";
  return s;
}

}  // namespace asymov::coordinator::family
