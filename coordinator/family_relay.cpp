// Family relay (after B1): N rooms of 7 x 6 m in a row, each joined to the next by a door that is
// open (2 m), narrow (1.1 m: F1 passes, F2 does not) or low (2 m under a beam at z 1.8: F2 passes,
// F1 does not). The payloads start in the first room and must end in the goal region of the last one;
// where a narrow and a low door are both on the way, no single robot can carry a payload all the way
// and the robots must hand it over.
//
// Solvable by construction: door d (between rooms d and d+1) gets a carrier, robot d, of a model that
// passes it, starting in room d (when there are fewer robots than doors, robot 0 carries through all
// of them and the later doors are made passable for its model). Robot d can reach any payload left
// in room d (a convex room), carry it through door d and leave it in room d+1 for robot d+1; the last
// carrier brings it into the goal region. The 1.5 m around each door and the goal region are kept
// free of starting bodies.
#include "family_geometry.h"

namespace asymov::coordinator::family {
namespace {

constexpr double kRoomW = 7.0, kRoomH = 6.0;
constexpr double kPitch = kRoomW + kWall;
enum Door { kOpen = 0, kNarrow = 1, kLow = 2 };
const char* const kDoorName[3] = {"open", "narrow", "low"};

bool fits(const Forklift* f, int door) { return door == kOpen || (door == kNarrow) == (f == &kF1); }

}  // namespace

StatusOr<FamilyScene> makeRelay(int rooms, int payloads, int robots, Random& rng) {
  FamilyScene s;
  const double width = rooms * kPitch - kWall;
  s.enclose({0, width, 0, kRoomH});
  const int doors = rooms - 1;
  std::vector<int> kind(static_cast<std::size_t>(doors));
  for (auto& k : kind) k = rng.below(3);
  std::vector<const Forklift*> model(static_cast<std::size_t>(robots));
  std::vector<int> room(static_cast<std::size_t>(robots));
  for (int i = 0; i < robots; ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (i < doors) {  // the carrier of door i
      model[u] = kind[u] == kNarrow ? &kF1 : kind[u] == kLow ? &kF2 : (rng.coin() ? &kF1 : &kF2);
      room[u] = i;
    } else {
      model[u] = i % 2 == 0 ? &kF1 : &kF2;
      room[u] = rng.below(rooms);
    }
  }
  for (int d = robots; d < doors; ++d) {  // robot 0 carries through the doors nobody else has
    const auto u = static_cast<std::size_t>(d);
    if (!fits(model[0], kind[u])) kind[u] = rng.coin() ? kOpen : (model[0] == &kF1 ? kNarrow : kLow);
  }
  bool narrow = false, low = false;
  std::string door_list;
  for (int d = 0; d < doors; ++d) {
    const auto u = static_cast<std::size_t>(d);
    narrow = narrow || kind[u] == kNarrow;
    low = low || kind[u] == kLow;
    door_list += std::string(d == 0 ? "" : ", ") + kDoorName[kind[u]];
  }

  std::vector<Box2> taken;
  for (int d = 0; d < doors; ++d) {
    const auto u = static_cast<std::size_t>(d);
    const double x = (d + 1) * kPitch - kWall / 2, half = kind[u] == kNarrow ? 0.55 : 1.0;
    s.wallAlongX(std::string("wall-") + std::to_string(d + 1), x, 0, kRoomH,
                 {{kRoomH / 2 - half, kRoomH / 2 + half}});
    if (kind[u] == kLow) {
      s.solids.push_back({std::string("beam-") + std::to_string(d + 1),
                          {x - 0.5, x + 0.5, kRoomH / 2 - 1.1, kRoomH / 2 + 1.1},
                          1.8,
                          2.0});
    }
    taken.push_back({x - 1.5, x + 1.5, kRoomH / 2 - 1.5, kRoomH / 2 + 1.5});
  }
  const double last = (rooms - 1) * kPitch;
  const Box2 goal{last + 3.5, last + 6.5, 0.5, kRoomH - 0.5};
  s.regions.push_back({"goal", goal});
  taken.push_back(goal);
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
      std::string("relay: ") + std::to_string(rooms) + " rooms in a row, doors " + door_list + "; " +
      std::to_string(payloads) + " payload(s) from the first room to the goal in the last, " +
      std::to_string(robots) + " robot(s)" +
      (narrow && low ? " (hand-over needed: a narrow door for F1, a low one for F2)" : "") +
      ".\nSolvable: each door has a carrier of a model that passes it, starting in the room before it.";
  return s;
}

}  // namespace asymov::coordinator::family
