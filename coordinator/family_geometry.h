// What the generated problem families share (docs/benchmarks.md "Generated families"): the seeded
// platform-independent Random, axis-aligned footprints, the F1/F2 fork-lift models, and FamilyScene —
// a scene in a local frame (walls and solids as boxes, bodies at quarter yaws) that
// emitFamilyInstance mirrors/rotates and writes as scene YAML plus the basic-problem PDDL.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "asymov/core/status.h"
#include "bench_gen.h"

namespace asymov::coordinator::family {

constexpr double kWall = 0.2;
constexpr double kWallHeight = 2.5;
constexpr double kBoxSize = 0.8;    // payload boxes 0.8 x 0.8 x 0.5
constexpr double kClearance = 0.3;  // free gap kept between sampled footprints and walls
constexpr int kMaxTries = 4000;

// Platform-independent uniform numbers from a 64-bit Mersenne twister (same seed -> same stream on
// every platform: no std::uniform_*_distribution).
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(engine_() >> 11) * 0x1.0p-53);
  }
  int below(int n) { return static_cast<int>(engine_() % static_cast<std::uint64_t>(n)); }
  int between(int lo, int hi) { return lo + below(hi - lo + 1); }  // lo..hi inclusive
  bool coin() { return below(2) == 1; }

 private:
  std::mt19937_64 engine_;
};

struct Box2 {
  double xmin, xmax, ymin, ymax;
  bool overlaps(const Box2& o, double gap) const {
    return xmin < o.xmax + gap && o.xmin < xmax + gap && ymin < o.ymax + gap && o.ymin < ymax + gap;
  }
  bool inside(const Box2& o, double margin) const {
    return xmin >= o.xmin + margin && xmax <= o.xmax - margin && ymin >= o.ymin + margin &&
           ymax <= o.ymax - margin;
  }
};

// Three decimals, the number text of every generated file.
std::string num(double v);

struct Forklift {
  const char* kind;
  double body_l, body_w, body_h, forks_l, forks_w;
  // Grasp distance from the base to the centre of an object `length` long (5 cm from the body).
  double graspX(double length) const { return body_l / 2 + 0.05 + length / 2; }
};
constexpr Forklift kF1{"F1", 1.2, 0.8, 2.2, 1.0, 0.6};  // tall (2.2 m), narrow (0.8 m)
constexpr Forklift kF2{"F2", 1.6, 1.3, 1.5, 1.2, 0.8};  // low (1.5 m), wide (1.3 m)

// Footprint (AABB) of a fork-lift at (x, y) with yaw quarter * pi/2, forks included.
Box2 forkliftFootprint(const Forklift& f, double x, double y, int quarter);
inline Box2 squareAt(double x, double y, double size) {
  return {x - size / 2, x + size / 2, y - size / 2, y + size / 2};
}

// A scene in its local frame, before mirroring/rotation. Every robot may grasp every object (both
// ends, the forks may overlap it), 5 cm in front of its body.
struct FamilyScene {
  struct Solid {  // a static box obstacle
    std::string name;
    Box2 box;
    double zmin = 0, zmax = kWallHeight;
  };
  struct Robot {
    std::string name;
    const Forklift* model;
    double x, y;
    int quarter;
  };
  struct Object {
    std::string name;
    double x, y;
    int quarter;
    double length, width, height;  // along the object's x, y, z
  };
  struct Region {
    std::string name;
    Box2 box;
  };
  std::string name;     // scene name
  std::string comment;  // leading comment lines (without '#'), what the instance is and why it is solvable
  Box2 bounds{};
  std::vector<Solid> solids;
  std::vector<Robot> robots;
  std::vector<Object> objects;
  std::vector<Region> regions;
  std::vector<std::pair<std::string, std::string>> goals;  // (object, region)
  std::string unsolvable;  // non-empty: why the instance cannot be solved (top of problem.pddl)

  // A wall of thickness kWall centred on x = `x` from y0 to y1, minus `openings` ([lo, hi] in y).
  void wallAlongX(const std::string& name, double x, double y0, double y1,
                  std::vector<std::pair<double, double>> openings = {});
  void wallAlongY(const std::string& name, double y, double x0, double x1,
                  std::vector<std::pair<double, double>> openings = {});
  // Walls around the interior rectangle `room` (centred kWall/2 outside it), one obstacle named
  // outer-wall; bounds = room + kWall.
  void enclose(const Box2& room);
};

// Samples a free footprint FOOTPRINT(x, y, quarter) with x in [x0, x1], y in [y0, y1] that stays
// `kClearance` inside `area` and `gap` away from every footprint of `taken`; appends it to `taken`.
class Sampler {
 public:
  Sampler(Random& rng, std::vector<Box2>& taken) : rng_(rng), taken_(taken) {}
  template <typename Footprint>
  bool sample(const Box2& area, double gap, Footprint footprint, double& x, double& y, int& quarter) {
    for (int t = 0; t < kMaxTries; ++t) {
      x = rng_.uniform(area.xmin, area.xmax);
      y = rng_.uniform(area.ymin, area.ymax);
      quarter = rng_.below(4);
      const Box2 b = footprint(x, y, quarter);
      if (!b.inside(area, kClearance)) continue;
      bool free = true;
      for (const auto& o : taken_) free = free && !b.overlaps(o, gap);
      if (!free) continue;
      taken_.push_back(b);
      return true;
    }
    return false;
  }

 private:
  Random& rng_;
  std::vector<Box2>& taken_;
};

// Mirror (x -> -x, then y -> -y) then rotation by `quarters` * 90 degrees, then a shift that keeps the
// bounds' lower corner where it was.
struct Orientation {
  bool mirror_x = false, mirror_y = false;
  int quarters = 0;
  static Orientation fromCode(int code) { return {(code & 1) != 0, (code & 2) != 0, (code >> 2) & 3}; }
  int code() const { return (mirror_x ? 1 : 0) | (mirror_y ? 2 : 0) | (quarters << 2); }
  std::string describe() const;
};

// Writes SCENE turned by ORIENTATION as scene YAML (docs/scene-format.md) with robots of the given
// steering (car-like: Reeds-Shepp, turning radius 1 m), loads it back and makes the basic problem.
StatusOr<WarehouseInstance> emitFamilyInstance(const FamilyScene& scene, const Orientation& orientation,
                                               bool carlike, const std::string& header);

// The families (family_*.cpp). Sizes are validated by generateFamily (bench_families.cpp).
StatusOr<FamilyScene> makeCrateWall(int columns, int rows, int payloads, int robots, Random& rng);
StatusOr<FamilyScene> makeRelay(int rooms, int payloads, int robots, Random& rng);
StatusOr<FamilyScene> makeClutter(int boxes, int payloads, int robots, Random& rng);

}  // namespace asymov::coordinator::family
