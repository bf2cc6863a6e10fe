// FamilyScene helpers and the writer that mirrors/rotates a family scene into scene YAML + PDDL
// (see family_geometry.h).
#include <algorithm>
#include <cstdio>

#include "asymov/core/diagnostics.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/hybrid/basic_problem.h"
#include "family_geometry.h"

namespace asymov::coordinator::family {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  const std::string s = buf;
  return s == "-0.000" ? "0.000" : s;
}

Box2 forkliftFootprint(const Forklift& f, double x, double y, int quarter) {
  const double back = f.body_l / 2, front = f.body_l / 2 + f.forks_l, half_w = f.body_w / 2;
  switch (quarter & 3) {
    case 0:
      return {x - back, x + front, y - half_w, y + half_w};
    case 1:
      return {x - half_w, x + half_w, y - back, y + front};
    case 2:
      return {x - front, x + back, y - half_w, y + half_w};
    default:
      return {x - half_w, x + half_w, y - front, y + back};
  }
}

namespace {

// Pieces of [from, to] not covered by `openings` (sorted, inside [from, to]).
std::vector<std::pair<double, double>> pieces(double from, double to,
                                              std::vector<std::pair<double, double>> openings) {
  std::vector<std::pair<double, double>> out;
  double at = from;
  for (const auto& [lo, hi] : openings) {
    if (lo > at) out.emplace_back(at, lo);
    at = std::max(at, hi);
  }
  if (to > at) out.emplace_back(at, to);
  return out;
}

const char* const kQuarterYaw[4] = {"0", "pi/2", "pi", "-pi/2"};

}  // namespace

void FamilyScene::wallAlongX(const std::string& wall, double x, double y0, double y1,
                             std::vector<std::pair<double, double>> openings) {
  for (const auto& [lo, hi] : pieces(y0, y1, std::move(openings)))
    solids.push_back({wall, {x - kWall / 2, x + kWall / 2, lo, hi}});
}

void FamilyScene::wallAlongY(const std::string& wall, double y, double x0, double x1,
                             std::vector<std::pair<double, double>> openings) {
  for (const auto& [lo, hi] : pieces(x0, x1, std::move(openings)))
    solids.push_back({wall, {lo, hi, y - kWall / 2, y + kWall / 2}});
}

void FamilyScene::enclose(const Box2& room) {
  const double h = kWall / 2;
  wallAlongY("outer-wall", room.ymin - h, room.xmin - kWall, room.xmax + kWall);
  wallAlongY("outer-wall", room.ymax + h, room.xmin - kWall, room.xmax + kWall);
  wallAlongX("outer-wall", room.xmin - h, room.ymin, room.ymax);
  wallAlongX("outer-wall", room.xmax + h, room.ymin, room.ymax);
  bounds = {room.xmin - kWall, room.xmax + kWall, room.ymin - kWall, room.ymax + kWall};
}

std::string Orientation::describe() const {
  std::string s = mirror_x ? "mirrored in x" : "";
  if (mirror_y) s += std::string(s.empty() ? "" : ", ") + "mirrored in y";
  if (quarters != 0) s += std::string(s.empty() ? "" : ", ") + "rotated by " + std::to_string(90 * quarters);
  return s.empty() ? "as built" : s;
}

StatusOr<WarehouseInstance> emitFamilyInstance(const FamilyScene& scene, const Orientation& orientation,
                                               bool carlike, const std::string& header) {
  auto turn = [&](double x, double y) {
    if (orientation.mirror_x) x = -x;
    if (orientation.mirror_y) y = -y;
    for (int k = 0; k < orientation.quarters; ++k) {
      const double t = x;
      x = -y;
      y = t;
    }
    return std::pair<double, double>{x, y};
  };
  auto turnBox = [&](const Box2& b) {
    const auto [ax, ay] = turn(b.xmin, b.ymin);
    const auto [bx, by] = turn(b.xmax, b.ymax);
    return Box2{std::min(ax, bx), std::max(ax, bx), std::min(ay, by), std::max(ay, by)};
  };
  const Box2 turned_bounds = turnBox(scene.bounds);
  const double dx = scene.bounds.xmin - turned_bounds.xmin, dy = scene.bounds.ymin - turned_bounds.ymin;
  auto place = [&](double x, double y) {
    const auto [tx, ty] = turn(x, y);
    return std::pair<double, double>{tx + dx, ty + dy};
  };
  auto placeBox = [&](const Box2& b) {
    const Box2 t = turnBox(b);
    return Box2{t.xmin + dx, t.xmax + dx, t.ymin + dy, t.ymax + dy};
  };
  auto quarter = [&](int q) {
    if (orientation.mirror_x) q = (6 - q) % 4;  // yaw -> pi - yaw
    if (orientation.mirror_y) q = (4 - q) % 4;  // yaw -> -yaw
    return (q + orientation.quarters) % 4;
  };

  std::string y = "# " + header + "\n";
  for (std::size_t at = 0; at < scene.comment.size();) {
    const auto end = scene.comment.find('\n', at);
    y += "# " + scene.comment.substr(at, end == std::string::npos ? std::string::npos : end - at) + "\n";
    at = end == std::string::npos ? scene.comment.size() : end + 1;
  }
  y += "# Orientation: " + orientation.describe() +
       "; steering: " + (carlike ? "car-like (Reeds-Shepp, r = 1 m)" : "holonomic") +
       ". Format: docs/scene-format.md.\n";
  const Box2 b = placeBox(scene.bounds);
  y += "format: 1\nname: " + scene.name + "\n";
  y += "bounds: {x: [" + num(b.xmin) + ", " + num(b.xmax) + "], y: [" + num(b.ymin) + ", " + num(b.ymax) +
       "]}\n\nobstacles:\n";
  for (std::size_t i = 0; i < scene.solids.size(); ++i) {
    const auto& s = scene.solids[i];
    if (i == 0 || scene.solids[i - 1].name != s.name) y += "  - name: " + s.name + "\n    shapes:\n";
    const Box2 p = placeBox(s.box);
    y += "      - {box: [" + num(p.xmax - p.xmin) + ", " + num(p.ymax - p.ymin) + ", " +
         num(s.zmax - s.zmin) + "], at: [" + num((p.xmin + p.xmax) / 2) + ", " + num((p.ymin + p.ymax) / 2) +
         (s.zmin == 0 ? "" : ", " + num((s.zmin + s.zmax) / 2)) + "]}\n";
  }
  y += "\nrobots:\n";
  for (const auto& r : scene.robots) {
    const auto [x, yy] = place(r.x, r.y);
    const Forklift& f = *r.model;
    y += "  - name: " + r.name + "                   # " + f.kind +
         "\n    steering: " + (carlike ? "reeds_shepp\n    turning_radius: 1.0" : "holonomic") +
         "\n    max_speed: 1.0\n    max_yaw_rate: 1.0\n    initial: [" + num(x) + ", " + num(yy) + ", " +
         kQuarterYaw[quarter(r.quarter)] + "]\n    shapes:\n      - {part: body, box: [" + num(f.body_l) +
         ", " + num(f.body_w) + ", " + num(f.body_h) + "], at: [0, 0]}\n      - {part: forks, box: [" +
         num(f.forks_l) + ", " + num(f.forks_w) + ", 0.1], at: [" + num(f.body_l / 2 + f.forks_l / 2) +
         ", 0]}\n";
  }
  y += "\nobjects:\n";
  for (const auto& o : scene.objects) {
    const auto [x, yy] = place(o.x, o.y);
    y += "  - {name: " + o.name + ", initial: [" + num(x) + ", " + num(yy) + ", " +
         kQuarterYaw[quarter(o.quarter)] + "], shapes: [{box: [" + num(o.length) + ", " + num(o.width) +
         ", " + num(o.height) + "], at: [0, 0]}]}\n";
  }
  y += "\ngrasps:                        # 5 cm between the object and the body\n";
  for (const auto& r : scene.robots) {
    for (const auto& o : scene.objects) {
      y += "  - {robot: " + r.name + ", object: " + o.name + ", object_in_robot: [" +
           num(r.model->graspX(o.length)) + ", 0, 0], both_ends: true, overlap_parts: [forks]}\n";
    }
  }
  y += "\nregions:\n";
  for (const auto& g : scene.regions) {
    const Box2 p = placeBox(g.box);
    y += "  - {name: " + g.name + ", x: [" + num(p.xmin) + ", " + num(p.xmax) + "], y: [" + num(p.ymin) +
         ", " + num(p.ymax) + "]}\n";
  }

  Diagnostics diagnostics;
  auto loaded = geometry::loadSceneFromString(y, scene.name + ".yaml", diagnostics);
  if (!loaded.isOk())
    return internalError("bench-gen wrote a scene that does not load:\n" + diagnostics.toString());
  hybrid::BasicProblemRequest request;
  request.problem_name = scene.name;
  request.goals = scene.goals;
  auto basic = hybrid::makeBasicProblem(*loaded, request);
  if (!basic.isOk()) return basic.status();
  std::string problem = "; " + header + "\n";
  if (!scene.unsolvable.empty()) problem += "; UNSOLVABLE: " + scene.unsolvable + "\n";
  return WarehouseInstance{y, basic->domain, problem + basic->problem};
}

}  // namespace asymov::coordinator::family
