// Footprints for drawing a plan.
#include "plan_drawing.h"

#include <octomap/octomap.h>

#include <cmath>
#include <memory>
#include <set>

namespace asymov::plan::internal {

using geometry::Pose2;
using geometry::Shape;

std::vector<Rect> octreeFootprint(const Shape& s) {
  std::vector<Rect> cells;
  std::unique_ptr<octomap::AbstractOcTree> any;
  std::unique_ptr<octomap::OcTree> tree;
  if (s.file.size() > 3 && s.file.substr(s.file.size() - 3) == ".bt") {
    tree = std::make_unique<octomap::OcTree>(0.05);
    if (!tree->readBinary(s.file)) return cells;
  } else {
    any.reset(octomap::AbstractOcTree::read(s.file));
    if (!dynamic_cast<octomap::OcTree*>(any.get())) return cells;
    tree.reset(static_cast<octomap::OcTree*>(any.release()));
  }
  std::set<std::pair<long, long>> seen;
  const Pose2 frame{s.offset.x, s.offset.y, s.offset.yaw};
  for (auto it = tree->begin_leafs(); it != tree->end_leafs() && cells.size() < 50000; ++it) {
    if (!tree->isNodeOccupied(*it)) continue;
    const double size = it.getSize();
    const Pose2 c = frame.compose({it.getX(), it.getY(), 0.0});
    if (!seen.insert({std::lround(c.x / size * 2), std::lround(c.y / size * 2)}).second) continue;
    cells.push_back({c.x - size / 2, c.x + size / 2, c.y - size / 2, c.y + size / 2});
  }
  return cells;
}

FclShape footprintShape(const Shape& s) {
  // Only the footprint is needed: primitives directly; files via their bounding box when readable.
  FclShape f;
  f.shape = s;
  if (s.kind == Shape::Kind::kBox) {
    const double hx = s.size_x / 2, hy = s.size_y / 2;
    f.corners = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  } else if (s.kind == Shape::Kind::kCylinder || s.kind == Shape::Kind::kSphere) {
    f.radius = s.size_x;
  } else if (auto full = makeFclShape(s); full.isOk()) {
    f = std::move(*full);
  }
  return f;
}

}  // namespace asymov::plan::internal
