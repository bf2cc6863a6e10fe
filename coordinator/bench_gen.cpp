// B6 warehouse generator and the B7 OctoMap maker (see bench_gen.h).
#include "bench_gen.h"

#include <octomap/OcTree.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include "asymov/core/diagnostics.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/hybrid/basic_problem.h"
#include "family_geometry.h"

namespace asymov::coordinator {
namespace {

using family::Box2;
using family::Forklift;
using family::forkliftFootprint;
using family::kBoxSize;
using family::kClearance;
using family::kF1;
using family::kF2;
using family::kMaxTries;
using family::kWall;
using family::num;
using family::Random;

constexpr double kRoomSize = 8.0;
constexpr double kPitch = kRoomSize + kWall;  // room i's interior starts at i * kPitch
constexpr double kDoorWidth = 2.0;
constexpr double kGoalSize = 2.0;
constexpr double kInset = 0.001;  // surface samples 1 mm inside the solid (faces on voxel boundaries)

struct Layout {
  int cols = 1, rows = 1, rooms = 1;
  double roomX(int r) const { return (r % cols) * kPitch; }
  double roomY(int r) const { return (r / cols) * kPitch; }
  bool exists(int c, int row) const {
    return c >= 0 && c < cols && row >= 0 && row < rows && row * cols + c < rooms;
  }
};

// Door zones (kept free of sampled bodies): 2.5 m around each door centre.
std::vector<Box2> doorZones(const Layout& l) {
  std::vector<Box2> zones;
  for (int r = 0; r < l.rooms; ++r) {
    const int c = r % l.cols, row = r / l.cols;
    const double x0 = l.roomX(r), y0 = l.roomY(r);
    if (l.exists(c + 1, row))
      zones.push_back({x0 + kRoomSize - 2.0, x0 + kRoomSize + 2.2, y0 + 2.5, y0 + 5.5});
    if (l.exists(c, row + 1))
      zones.push_back({x0 + 2.5, x0 + 5.5, y0 + kRoomSize - 2.0, y0 + kRoomSize + 2.2});
  }
  return zones;
}

}  // namespace

StatusOr<WarehouseInstance> generateWarehouse(const WarehouseSpec& spec) {
  if (spec.rooms < 1 || spec.rooms > 64) return invalidArgument("bench-gen: --rooms must be in 1..64");
  if (spec.robots < 1 || spec.robots > 4 * spec.rooms)
    return invalidArgument("bench-gen: --robots must be in 1..4 per room");
  if (spec.boxes < 1 || spec.boxes > 4 * spec.rooms)
    return invalidArgument("bench-gen: --boxes must be in 1..4 per room");
  Layout l;
  l.rooms = spec.rooms;
  l.cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(spec.rooms))));
  l.rows = (spec.rooms + l.cols - 1) / l.cols;
  Random rng(spec.seed);
  const double width = l.cols * kPitch - kWall, height = l.rows * kPitch - kWall;  // interior [0, width]

  // Goal cells: the four 2 x 2 corners of each room (clear of the doors), shuffled.
  std::vector<std::pair<int, Box2>> cells;  // (room, region)
  for (int r = 0; r < l.rooms; ++r) {
    for (double cx : {1.5, 6.5}) {
      for (double cy : {1.5, 6.5}) {
        const double x = l.roomX(r) + cx, y = l.roomY(r) + cy;
        cells.push_back({r, {x - kGoalSize / 2, x + kGoalSize / 2, y - kGoalSize / 2, y + kGoalSize / 2}});
      }
    }
  }
  for (std::size_t i = cells.size(); i > 1; --i)
    std::swap(cells[i - 1], cells[static_cast<std::size_t>(rng.below(static_cast<int>(i)))]);

  std::vector<Box2> taken = doorZones(l);
  auto sampleFree = [&](auto footprint, int room, Box2& out, double& x, double& y, int& quarter) {
    for (int t = 0; t < kMaxTries; ++t) {
      const int r = room >= 0 ? room : rng.below(l.rooms);
      x = l.roomX(r) + rng.uniform(0.0, kRoomSize);
      y = l.roomY(r) + rng.uniform(0.0, kRoomSize);
      quarter = rng.below(4);
      const Box2 b = footprint(x, y, quarter);
      const double x0 = l.roomX(r), y0 = l.roomY(r);
      if (b.xmin < x0 + kClearance || b.xmax > x0 + kRoomSize - kClearance || b.ymin < y0 + kClearance ||
          b.ymax > y0 + kRoomSize - kClearance)
        continue;
      bool free = true;
      for (const auto& o : taken) free = free && !b.overlaps(o, kClearance);
      if (!free) continue;
      taken.push_back(b);
      out = b;
      return true;
    }
    return false;
  };
  const char* const quarter_yaw[4] = {"0", "pi/2", "pi", "-pi/2"};

  std::string y = "# B6 — warehouse scaling instance written by `asymov bench-gen --rooms " +
                  std::to_string(spec.rooms) + " --robots " + std::to_string(spec.robots) + " --boxes " +
                  std::to_string(spec.boxes) + " --seed " + std::to_string(spec.seed) +
                  "`.\n# Spec: docs/benchmarks.md \"B6\"; format: docs/scene-format.md.\n";
  y += "format: 1\nname: b6-warehouse-r" + std::to_string(spec.rooms) + "-k" + std::to_string(spec.robots) +
       "-m" + std::to_string(spec.boxes) + "-s" + std::to_string(spec.seed) + "\n";
  y += "bounds: {x: [" + num(-kWall) + ", " + num(width + kWall) + "], y: [" + num(-kWall) + ", " +
       num(height + kWall) + "]}\n";
  y += "defaults: {wall_thickness: 0.2, wall_height: 2.5}\n\nobstacles:\n";
  // Walls on the lines x = k * pitch - 0.1 (k = 0..cols) and y = k * pitch - 0.1, with a 2 m door in the
  // middle of every wall between two existing rooms.
  for (int k = 0; k <= l.cols; ++k) {
    std::string openings;
    for (int row = 0; row < l.rows; ++row) {
      if (l.exists(k - 1, row) && l.exists(k, row)) {
        const double c = row * kPitch + kRoomSize / 2;
        openings += (openings.empty() ? "" : ", ") + std::string("[") + num(c - kDoorWidth / 2) + ", " +
                    num(c + kDoorWidth / 2) + "]";
      }
    }
    y += "  - name: wall-x" + std::to_string(k) + "\n    wall: {along_x: " + num(k * kPitch - kWall / 2) +
         ", from: " + num(-kWall) + ", to: " + num(height + kWall) +
         (openings.empty() ? "" : ", openings: [" + openings + "]") + "}\n";
  }
  for (int k = 0; k <= l.rows; ++k) {
    std::string openings;
    for (int c = 0; c < l.cols; ++c) {
      if (l.exists(c, k - 1) && l.exists(c, k)) {
        const double m = c * kPitch + kRoomSize / 2;
        openings += (openings.empty() ? "" : ", ") + std::string("[") + num(m - kDoorWidth / 2) + ", " +
                    num(m + kDoorWidth / 2) + "]";
      }
    }
    y += "  - name: wall-y" + std::to_string(k) + "\n    wall: {along_y: " + num(k * kPitch - kWall / 2) +
         ", from: " + num(-kWall) + ", to: " + num(width + kWall) +
         (openings.empty() ? "" : ", openings: [" + openings + "]") + "}\n";
  }
  for (int r = l.rooms; r < l.cols * l.rows; ++r) {  // missing rooms of the last row: solid
    y += "  - name: fill-" + std::to_string(r) + "\n    shapes:\n      - {box: [" + num(kRoomSize) + ", " +
         num(kRoomSize) + ", 2.5], at: [" + num(l.roomX(r) + kRoomSize / 2) + ", " +
         num(l.roomY(r) + kRoomSize / 2) + "]}\n";
  }

  y += "\nrobots:\n";
  for (int i = 0; i < spec.robots; ++i) {
    const Forklift& f = i % 2 == 0 ? kF1 : kF2;
    Box2 b{};
    double x = 0, yy = 0;
    int q = 0;
    if (!sampleFree([&](double px, double py, int pq) { return forkliftFootprint(f, px, py, pq); },
                    i % l.rooms, b, x, yy, q))
      return invalidArgument("bench-gen: no free placement for robot " + std::to_string(i + 1));
    y += "  - name: r" + std::to_string(i + 1) + "                   # " + f.kind +
         "\n    steering: holonomic\n"
         "    max_speed: 1.0\n    max_yaw_rate: 1.0\n    initial: [" +
         num(x) + ", " + num(yy) + ", " + quarter_yaw[q] +
         "]\n"
         "    shapes:\n      - {part: body, box: [" +
         num(f.body_l) + ", " + num(f.body_w) + ", " + num(f.body_h) +
         "], at: [0, 0]}\n      - {part: forks, box: [" + num(f.forks_l) + ", " + num(f.forks_w) +
         ", 0.1], at: [" + num(f.body_l / 2 + f.forks_l / 2) + ", 0]}\n";
  }
  for (const auto& c : cells) taken.push_back(c.second);  // boxes never start in a goal cell
  y += "\nobjects:\n";
  std::vector<int> box_room(static_cast<std::size_t>(spec.boxes));
  for (int i = 0; i < spec.boxes; ++i) {
    Box2 b{};
    double x = 0, yy = 0;
    int q = 0;
    auto footprint = [](double px, double py, int) {
      return Box2{px - kBoxSize / 2, px + kBoxSize / 2, py - kBoxSize / 2, py + kBoxSize / 2};
    };
    if (!sampleFree(footprint, -1, b, x, yy, q))
      return invalidArgument("bench-gen: no free placement for box " + std::to_string(i + 1));
    box_room[static_cast<std::size_t>(i)] = static_cast<int>(std::floor((yy + kWall) / kPitch)) * l.cols +
                                            static_cast<int>(std::floor((x + kWall) / kPitch));
    y += "  - {name: b" + std::to_string(i + 1) + ", initial: [" + num(x) + ", " + num(yy) + ", " +
         quarter_yaw[q] + "], shapes: [{box: [0.8, 0.8, 0.5], at: [0, 0]}]}\n";
  }
  y += "\ngrasps:                        # 5 cm between the box and the body\n";
  for (int i = 0; i < spec.robots; ++i) {
    const Forklift& f = i % 2 == 0 ? kF1 : kF2;
    for (int j = 0; j < spec.boxes; ++j) {
      y += "  - {robot: r" + std::to_string(i + 1) + ", object: b" + std::to_string(j + 1) +
           ", object_in_robot: [" + num(f.graspX(kBoxSize)) +
           ", 0, 0], both_ends: true, overlap_parts: [forks]}\n";
    }
  }
  // Goal regions: a shuffled corner cell per box, preferring a room other than the box's own.
  y += "\nregions:\n";
  hybrid::BasicProblemRequest request;
  request.problem_name = "b6-warehouse";
  std::vector<bool> used(cells.size(), false);
  for (int j = 0; j < spec.boxes; ++j) {
    std::size_t pick = cells.size();
    for (std::size_t c = 0; c < cells.size() && pick == cells.size(); ++c) {
      if (!used[c] && (l.rooms == 1 || cells[c].first != box_room[static_cast<std::size_t>(j)])) pick = c;
    }
    for (std::size_t c = 0; c < cells.size() && pick == cells.size(); ++c) {
      if (!used[c]) pick = c;
    }
    used[pick] = true;
    const Box2& g = cells[pick].second;
    const std::string name = "goal-b" + std::to_string(j + 1);
    y += "  - {name: " + name + ", x: [" + num(g.xmin) + ", " + num(g.xmax) + "], y: [" + num(g.ymin) + ", " +
         num(g.ymax) + "]}\n";
    request.goals.emplace_back("b" + std::to_string(j + 1), name);
  }

  Diagnostics diagnostics;
  auto scene = geometry::loadSceneFromString(y, "bench-gen.yaml", diagnostics);
  if (!scene.isOk())
    return internalError("bench-gen wrote a scene that does not load:\n" + diagnostics.toString());
  auto basic = hybrid::makeBasicProblem(*scene, request);
  if (!basic.isOk()) return basic.status();
  return WarehouseInstance{y, basic->domain, basic->problem};
}

Status writeInstance(const WarehouseInstance& instance, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return invalidArgument(dir + ": cannot create the directory: " + ec.message());
  const std::pair<const char*, const std::string*> files[] = {{"scene.yaml", &instance.scene_yaml},
                                                              {"domain.pddl", &instance.domain},
                                                              {"problem.pddl", &instance.problem}};
  for (const auto& [name, text] : files) {
    const std::string path = dir + "/" + name;
    std::ofstream out(path, std::ios::binary);
    out << *text;
    if (!out) return invalidArgument(path + ": cannot write");
  }
  return Status::ok();
}

Status writeWarehouse(const WarehouseSpec& spec, const std::string& dir) {
  auto instance = generateWarehouse(spec);
  if (!instance.isOk()) return instance.status();
  return writeInstance(*instance, dir);
}

Status writeSceneOctomap(const std::string& scene_file, const std::string& out_bt, double resolution,
                         std::size_t* voxels) {
  if (!(resolution > 0.0)) return invalidArgument("bench-octomap: the resolution must be > 0");
  Diagnostics diagnostics;
  auto scene = geometry::loadScene(scene_file, diagnostics);
  if (!scene.isOk()) return invalidArgument(diagnostics.toString());
  octomap::OcTree tree(resolution);
  const double step = resolution / 2.5;  // denser than the voxels: no holes in the surfaces
  auto mark = [&](double x, double y, double z) {
    tree.updateNode(octomap::point3d(float(x), float(y), float(z)), true, true);
  };
  for (const auto& obstacle : scene->obstacles) {
    if (!obstacle.absent_when.empty()) continue;  // conditional obstacles stay primitives
    for (const auto& s : obstacle.shapes) {
      const double c = std::cos(s.offset.yaw), sn = std::sin(s.offset.yaw);
      auto local = [&](double lx, double ly, double lz) {
        mark(s.offset.x + c * lx - sn * ly, s.offset.y + sn * lx + c * ly, s.offset.z + lz);
      };
      if (s.kind == geometry::Shape::Kind::kBox) {
        const double hx = s.size_x / 2 - kInset, hy = s.size_y / 2 - kInset, hz = s.size_z / 2 - kInset;
        const int nx = std::max(1, int(std::ceil(s.size_x / step))),
                  ny = std::max(1, int(std::ceil(s.size_y / step))),
                  nz = std::max(1, int(std::ceil(s.size_z / step)));
        for (int i = 0; i <= nx; ++i) {
          for (int j = 0; j <= ny; ++j) {
            const double lx = -hx + 2 * hx * i / nx, ly = -hy + 2 * hy * j / ny;
            local(lx, ly, -hz);
            local(lx, ly, hz);
          }
        }
        for (int k = 0; k <= nz; ++k) {
          const double lz = -hz + 2 * hz * k / nz;
          for (int i = 0; i <= nx; ++i) {
            local(-hx + 2 * hx * i / nx, -hy, lz);
            local(-hx + 2 * hx * i / nx, hy, lz);
          }
          for (int j = 0; j <= ny; ++j) {
            local(-hx, -hy + 2 * hy * j / ny, lz);
            local(hx, -hy + 2 * hy * j / ny, lz);
          }
        }
      } else if (s.kind == geometry::Shape::Kind::kCylinder) {
        const double r = s.size_x, h = s.size_z;
        const int na = std::max(8, int(std::ceil(2 * std::numbers::pi * r / step))),
                  nz = std::max(1, int(std::ceil(h / step)));
        for (int k = 0; k <= nz; ++k) {
          for (int a = 0; a < na; ++a) {
            const double t = 2 * std::numbers::pi * a / na;
            local(r * std::cos(t), r * std::sin(t), -h / 2 + h * k / nz);
          }
        }
      } else if (s.kind == geometry::Shape::Kind::kSphere) {
        const double r = s.size_x;
        const int n = std::max(8, int(std::ceil(std::numbers::pi * r / step)));
        for (int i = 0; i <= n; ++i) {
          const double phi = std::numbers::pi * i / n;
          const int na = std::max(1, int(std::ceil(2 * n * std::sin(phi))));
          for (int a = 0; a < na; ++a) {
            const double t = 2 * std::numbers::pi * a / na;
            local(r * std::sin(phi) * std::cos(t), r * std::sin(phi) * std::sin(t), r * std::cos(phi));
          }
        }
      } else {
        return invalidArgument(scene_file + ": obstacle '" + obstacle.name +
                               "': bench-octomap samples primitives only, not mesh/OctoMap shapes");
      }
    }
  }
  tree.updateInnerOccupancy();
  tree.prune();
  if (voxels != nullptr) {
    std::size_t n = 0;
    for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
      if (tree.isNodeOccupied(*it)) ++n;
    }
    *voxels = n;
  }
  if (!tree.writeBinary(out_bt)) return invalidArgument(out_bt + ": cannot write the OctoMap");
  return Status::ok();
}

}  // namespace asymov::coordinator
