// Family crate-wall (after B2, FFRob's wall-NAMO): a room 8 m deep whose middle is closed by a wall of
// K columns x R rows of movable crates (0.6 x 0.6 x 1.0, columns 1.2 m apart, rows 1.3 m apart: every
// gap 0.7 m or less, narrower than F1's 0.8 m), topped by a fixed solid block when R rows do not reach
// the north wall. P payloads and the robots (F1/F2 alternating) start west of the wall; every payload
// must end in the goal region east of it.
//
// Solvable by construction: every robot can grasp every crate from the west (both ends); taking out
// the K crates of one row (nearest first, each parked on the west side, which keeps at least
// 4.2 x 8 m minus the starting bodies free) opens a passage at least 1.65 m wide across the wall
// (two rows minus a crate, or a row and the wall), wider than F2 (1.3 m) and than a payload carried
// by either robot; the goal region (>= 2.3 x 6 m) holds three payloads side by side.
#include "family_geometry.h"

namespace asymov::coordinator::family {
namespace {

constexpr double kCrate = 0.6;
constexpr double kColumnPitch = 1.2;
constexpr double kRowPitch = 1.3;
constexpr double kHeight = 8.0;    // room depth (y)
constexpr double kSideZone = 4.8;  // from each side wall to the nearest column centre

}  // namespace

StatusOr<FamilyScene> makeCrateWall(int columns, int rows, int payloads, int robots, Random& rng) {
  FamilyScene s;
  const double first = kSideZone, last = kSideZone + kColumnPitch * (columns - 1);
  const double width = last + kSideZone;
  s.enclose({0, width, 0, kHeight});
  s.name = std::string("crate-wall-k") + std::to_string(columns) + "-r" + std::to_string(rows) + "-p" +
           std::to_string(payloads) + "-n" + std::to_string(robots);
  s.comment = std::string("crate-wall: ") + std::to_string(columns) + " x " + std::to_string(rows) +
              " crates across the room (gaps <= 0.7 m), " + std::to_string(payloads) + " payload(s) and " +
              std::to_string(robots) +
              " robot(s) west of it, the goal region east.\n"
              "Solvable: removing the crates of one row opens a passage >= 1.65 m wide (F2 is 1.3 m).";
  const double band_top = rows * kRowPitch;  // crates fill y in [0, band_top] (0.35 m gaps at the ends)
  if (band_top + 0.35 < kHeight) {
    s.solids.push_back(
        {"wall-top", {first - kCrate / 2, last + kCrate / 2, band_top + 0.35, kHeight}, 0, kWallHeight});
  }
  std::vector<Box2> taken;
  Sampler sampler(rng, taken);
  const Box2 west{0, first - kCrate / 2, 0, kHeight};
  for (int i = 0; i < robots; ++i) {
    const Forklift* f = i % 2 == 0 ? &kF1 : &kF2;
    double x = 0, y = 0;
    int q = 0;
    if (!sampler.sample(
            west, kClearance, [&](double px, double py, int pq) { return forkliftFootprint(*f, px, py, pq); },
            x, y, q))
      return invalidArgument(std::string("bench-gen: crate-wall: no free placement for robot ") +
                             std::to_string(i + 1));
    s.robots.push_back({std::string("r") + std::to_string(i + 1), f, x, y, q});
  }
  const Box2 goal{last + 2.0, width - 0.5, 1.0, kHeight - 1.0};
  s.regions.push_back({"goal", goal});
  for (int j = 0; j < payloads; ++j) {
    double x = 0, y = 0;
    int q = 0;
    if (!sampler.sample(
            west, kClearance, [](double px, double py, int) { return squareAt(px, py, kBoxSize); }, x, y, q))
      return invalidArgument(std::string("bench-gen: crate-wall: no free placement for payload ") +
                             std::to_string(j + 1));
    const std::string name = std::string("payload") + std::to_string(j + 1);
    s.objects.push_back({name, x, y, q, kBoxSize, kBoxSize, 0.5});
    s.goals.emplace_back(name, "goal");
  }
  for (int c = 0; c < columns; ++c) {
    for (int r = 0; r < rows; ++r) {
      std::string name = "c";  // cCR as in B2
      name += std::to_string((c + 1) * 10 + r + 1);
      s.objects.push_back(
          {name, first + kColumnPitch * c, kRowPitch / 2 + kRowPitch * r, 0, kCrate, kCrate, 1.0});
    }
  }
  return s;
}

}  // namespace asymov::coordinator::family
