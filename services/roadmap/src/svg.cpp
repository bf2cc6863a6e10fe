// renderSvg: top-view SVG of a scene and a roadmap.
#include "asymov/roadmap/svg.h"

#include <cmath>
#include <sstream>

namespace asymov::roadmap {
namespace {

class SvgWriter {
 public:
  SvgWriter(const geometry::Bounds2& b, double scale) : b_(b), s_(scale) {
    out_.precision(4);
    out_ << std::fixed;
  }
  double px(double x) const { return (x - b_.xmin + kMargin) * s_; }
  double py(double y) const { return (b_.ymax - y + kMargin) * s_; }
  double width() const { return (b_.xmax - b_.xmin + 2 * kMargin) * s_; }
  double height() const { return (b_.ymax - b_.ymin + 2 * kMargin) * s_; }
  std::ostringstream& out() { return out_; }

  // The footprint of a shape placed at `pose` (body frame -> world).
  void shape(const geometry::Shape& shape, const Pose2& pose, const std::string& style) {
    const Pose2 centre = pose.compose({shape.offset.x, shape.offset.y, shape.offset.yaw});
    using Kind = geometry::Shape::Kind;
    if (shape.kind == Kind::kBox) {
      const double hx = shape.size_x / 2, hy = shape.size_y / 2;
      const double c = std::cos(centre.yaw), s = std::sin(centre.yaw);
      out_ << "<polygon style=\"" << style << "\" points=\"";
      const double corners[4][2] = {{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}};
      for (const auto& k : corners)
        out_ << px(centre.x + c * k[0] - s * k[1]) << ',' << py(centre.y + s * k[0] + c * k[1]) << ' ';
      out_ << "\"/>\n";
    } else if (shape.kind == Kind::kCylinder || shape.kind == Kind::kSphere) {
      out_ << "<circle style=\"" << style << "\" cx=\"" << px(centre.x) << "\" cy=\"" << py(centre.y)
           << "\" r=\"" << shape.size_x * s_ << "\"/>\n";
    } else {
      out_ << "<!-- " << (shape.kind == Kind::kMesh ? "mesh" : "octomap") << " " << shape.file
           << " not drawn -->\n";
    }
  }

 private:
  static constexpr double kMargin = 0.5;
  geometry::Bounds2 b_;
  double s_;
  std::ostringstream out_;
};

}  // namespace

std::string renderSvg(const geometry::Scene& scene, const Roadmap& roadmap, const SvgOptions& options) {
  const geometry::Bounds2 b = scene.bounds;
  SvgWriter w(b, options.pixels_per_metre);
  auto& o = w.out();
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w.width() << "\" height=\"" << w.height()
    << "\">\n";
  o << "<!-- asymov roadmap " << roadmap.world().bodyName(roadmap.body()) << " "
    << roadmapTypeName(roadmap.type()) << ": " << roadmap.numNodes() << " nodes, " << roadmap.numEdges()
    << " edges, " << roadmap.numComponents() << " components -->\n";
  o << "<rect x=\"" << w.px(b.xmin) << "\" y=\"" << w.py(b.ymax) << "\" width=\""
    << (b.xmax - b.xmin) * options.pixels_per_metre << "\" height=\""
    << (b.ymax - b.ymin) * options.pixels_per_metre << "\" style=\"fill:#fafafa;stroke:#000\"/>\n";
  for (const auto& obstacle : scene.obstacles) {
    const std::string style = obstacle.absent_when.empty()
                                  ? "fill:#555;stroke:none;fill-opacity:0.8"
                                  : "fill:#c90;stroke:#000;stroke-dasharray:4,2;fill-opacity:0.5";
    for (const auto& s : obstacle.shapes) w.shape(s, {}, style);
  }
  for (const auto& object : scene.objects)
    for (const auto& s : object.shapes) w.shape(s, object.initial, "fill:#36c;fill-opacity:0.6;stroke:#024");
  for (const auto& robot : scene.robots)
    for (const auto& s : robot.shapes) w.shape(s, robot.initial, "fill:#3a3;fill-opacity:0.5;stroke:#030");
  if (options.draw_edges) {
    o << "<g style=\"fill:none;stroke:#48f;stroke-width:1;stroke-opacity:0.7\">\n";
    for (EdgeId e = 0; e < static_cast<EdgeId>(roadmap.numEdges()); ++e) {
      const auto& edge = roadmap.edges()[static_cast<std::size_t>(e)];
      std::vector<Pose2> poses;
      if (roadmap.steering().steering() == geometry::Steering::kHolonomic) {
        poses = {roadmap.node(edge.a), roadmap.node(edge.b)};
      } else {
        poses = roadmap.edgePoses(e, edge.a);
      }
      o << "<polyline points=\"";
      for (std::size_t i = 0; i < poses.size(); i += 8)
        o << w.px(poses[i].x) << ',' << w.py(poses[i].y) << ' ';
      if ((poses.size() - 1) % 8 != 0) o << w.px(poses.back().x) << ',' << w.py(poses.back().y);
      o << "\"/>\n";
    }
    o << "</g>\n";
  }
  if (options.draw_nodes) {
    o << "<g style=\"fill:#028;stroke:none\">\n";
    for (NodeId n = 0; n < static_cast<NodeId>(roadmap.numNodes()); ++n) {
      const Pose2& p = roadmap.node(n);
      o << "<circle cx=\"" << w.px(p.x) << "\" cy=\"" << w.py(p.y) << "\" r=\"2\"/>";
      o << "<line x1=\"" << w.px(p.x) << "\" y1=\"" << w.py(p.y) << "\" x2=\""
        << w.px(p.x + 0.2 * std::cos(p.yaw)) << "\" y2=\"" << w.py(p.y + 0.2 * std::sin(p.yaw))
        << "\" style=\"stroke:#028\"/>\n";
    }
    o << "</g>\n";
  }
  for (const Path& path : options.paths) {
    o << "<polyline style=\"fill:none;stroke:#d00;stroke-width:2\" points=\"";
    for (const Pose2& p : path.waypoints) o << w.px(p.x) << ',' << w.py(p.y) << ' ';
    o << "\"/>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace asymov::roadmap
