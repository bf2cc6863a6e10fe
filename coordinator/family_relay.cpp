// Family relay (after B1): N rooms of 10 x 7 m in a row. A payload's way has N legs: the N - 1 doors
// and the goal's access at the east end of the last room. Each leg is open (a 2 m door; the goal
// region free), narrow (a 1.1 m door; the goal in an alcove behind a 1.1 m opening: F1 passes, F2
// does not) or low (a 2 m door under a beam at z 1.8 m; the goal under a beam: F2 passes, F1 does
// not). The payloads start in the first room. Where a narrow and a low leg are both on the way, no
// single robot can bring a payload all the way and the robots must hand it over.
//
// Solvable by construction: leg d gets a carrier, robot d, of a model that passes it, starting in
// room d (with fewer robots than legs, the last robot carries on through the remaining legs, which
// are made passable for its model). Robot d can reach any payload left in room d (the rooms are
// convex up to their legs), carry it through door d and leave it in room d+1 for robot d+1; the last
// carrier brings it into the goal region: the access zone is 4 m deep and its goal region 3.3 m,
// room for three payloads in a line behind the 1.1 m opening, each brought in straight (also by a
// car-like robot) while the ones before stand deeper. The 1.5 m around each door and the goal's access zone
// are kept free of starting bodies, so nothing starts under a beam.
#include <algorithm>

#include "family_geometry.h"

namespace asymov::coordinator::family {
namespace {

constexpr double kRoomW = 10.0, kRoomH = 7.0;
constexpr double kAccess = 4.0;  // depth of the goal's access zone (alcove, beam) at the east end
constexpr double kPitch = kRoomW + kWall;
enum Leg { kOpen = 0, kNarrow = 1, kLow = 2 };
const char* const kLegName[3] = {"open", "narrow", "low"};

bool fits(const Forklift* f, int leg) { return leg == kOpen || (leg == kNarrow) == (f == &kF1); }
const Forklift* carrierOf(int leg, Random& rng) {
  return leg == kNarrow ? &kF1 : leg == kLow ? &kF2 : (rng.coin() ? &kF1 : &kF2);
}

}  // namespace

StatusOr<FamilyScene> makeRelay(int rooms, int payloads, int robots, Random& rng) {
  FamilyScene s;
  const double width = rooms * kPitch - kWall, mid = kRoomH / 2;
  s.enclose({0, width, 0, kRoomH});
  const int legs = rooms;  // rooms - 1 doors, then the goal's access
  std::vector<int> kind(static_cast<std::size_t>(legs));
  for (auto& k : kind) k = rng.below(3);
  std::vector<const Forklift*> model(static_cast<std::size_t>(robots));
  std::vector<int> room(static_cast<std::size_t>(robots));
  for (int i = 0; i < robots; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (i < legs) {  // the carrier of leg i
      model[u] = carrierOf(kind[u], rng);
      room[u] = i;
    } else {
      model[u] = i % 2 == 0 ? &kF1 : &kF2;
      room[u] = rng.below(rooms);
    }
  }
  const Forklift* last_carrier = model[static_cast<std::size_t>(std::min(robots, legs) - 1)];
  for (int d = robots; d < legs; ++d) {  // the last robot carries on through the legs nobody else has
    const auto u = static_cast<std::size_t>(d);
    if (!fits(last_carrier, kind[u])) kind[u] = rng.coin() ? kOpen : (last_carrier == &kF1 ? kNarrow : kLow);
  }
  bool narrow = false, low = false;
  std::string leg_list;
  for (int d = 0; d < legs; ++d) {
    const auto u = static_cast<std::size_t>(d);
    narrow = narrow || kind[u] == kNarrow;
    low = low || kind[u] == kLow;
    leg_list += std::string(d == 0 ? "" : ", ") + kLegName[kind[u]];
  }

  std::vector<Box2> taken;
  for (int d = 0; d + 1 < legs; ++d) {
    const auto u = static_cast<std::size_t>(d);
    const double x = (d + 1) * kPitch - kWall / 2, half = kind[u] == kNarrow ? 0.55 : 1.0;
    s.wallAlongX(std::string("wall-") + std::to_string(d + 1), x, 0, kRoomH, {{mid - half, mid + half}});
    if (kind[u] == kLow) {
      s.solids.push_back(
          {std::string("beam-") + std::to_string(d + 1), {x - 0.5, x + 0.5, mid - 1.1, mid + 1.1}, 1.8, 2.0});
    }
    taken.push_back({x - 1.5, x + 1.5, mid - 1.5, mid + 1.5});
  }
  // The goal's access: east of ax in the last room.
  const double last = (rooms - 1) * kPitch, end = last + kRoomW, ax = end - kAccess;
  const int access = kind.back();
  Box2 goal{ax - 1.0, end - 0.5, 0.5, kRoomH - 0.5};
  if (access == kNarrow) {
    s.wallAlongX("alcove", ax, 0, kRoomH, {{mid - 0.55, mid + 0.55}});
    goal = {ax + 0.4, end - 0.3, mid - 1.2, mid + 1.2};
  } else if (access == kLow) {
    s.solids.push_back({"beam-goal", {ax - 0.1, end, 0, kRoomH}, 1.8, 2.0});
    goal = {ax + 0.4, end - 0.3, mid - 1.5, mid + 1.5};
  }
  s.regions.push_back({"goal", goal});
  taken.push_back({ax - 1.5, end, 0, kRoomH});
  auto roomBox = [](int r) { return Box2{r * kPitch, r * kPitch + kRoomW, 0, kRoomH}; };

  Sampler sampler(rng, taken);
  for (int i = 0; i < robots; ++i) {
    const auto u = static_cast<std::size_t>(i);
    double x = 0, y = 0;
    int q = 0;
    const Forklift* f = model[u];
    if (!sampler.sample(
            roomBox(room[u]), kClearance,
            [&](double px, double py, int pq) { return forkliftFootprint(*f, px, py, pq); }, x, y, q))
      return invalidArgument(std::string("bench-gen: relay: no free placement for robot ") +
                             std::to_string(i + 1));
    s.robots.push_back({std::string("r") + std::to_string(i + 1), f, x, y, q});
  }
  for (int j = 0; j < payloads; ++j) {
    double x = 0, y = 0;
    int q = 0;
    if (!sampler.sample(
            roomBox(0), kClearance, [](double px, double py, int) { return squareAt(px, py, kBoxSize); }, x,
            y, q))
      return invalidArgument(std::string("bench-gen: relay: no free placement for payload ") +
                             std::to_string(j + 1));
    const std::string name = std::string("payload") + std::to_string(j + 1);
    s.objects.push_back({name, x, y, q, kBoxSize, kBoxSize, 0.5});
    s.goals.emplace_back(name, "goal");
  }
  s.name = std::string("relay-r") + std::to_string(rooms) + "-p" + std::to_string(payloads) + "-n" +
           std::to_string(robots);
  s.comment =
      std::string("relay: ") + std::to_string(rooms) +
      " rooms in a row; legs (doors, then the goal's access) " + leg_list + "; " + std::to_string(payloads) +
      " payload(s) from the first room to the goal in the last, " + std::to_string(robots) + " robot(s)" +
      (narrow && low ? " (hand-over needed: a narrow leg for F1 only, a low one for F2 only)" : "") +
      ".\nSolvable: each leg has a carrier of a model that passes it, starting in the room before it.";
  return s;
}

}  // namespace asymov::coordinator::family
