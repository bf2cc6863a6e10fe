// sceneMarkers / planMarkers: bodies, regions and paths as RViz 2 primitives. Shapes map to CUBE
// (box, full extents), CYLINDER (diameter, diameter, height), SPHERE (diameter) and MESH_RESOURCE
// ("file://" + path); OctoMap shapes are not drawn.
#include "internal/markers.h"

#include <algorithm>
#include <array>
#include <map>

#include "asymov/plan/plan_colours.h"
#include "asymov/ros2/topics.h"
#include "internal/dds_conversions.h"

namespace asymov::ros2::internal {

namespace {

namespace vm = visualization_msgs::msg;
using Rgba = std::array<float, 4>;

constexpr Rgba kObstacleColor{0.45F, 0.45F, 0.5F, 1.0F};
constexpr Rgba kObjectColor{plan::kObjectColour.r, plan::kObjectColour.g, plan::kObjectColour.b, 1.0F};
constexpr Rgba kPlacementColor{0.9F, 0.6F, 0.2F, 0.5F};
constexpr Rgba kRegionColor{0.2F, 0.8F, 0.3F, 0.25F};
constexpr Rgba kGoalColor{0.95F, 0.85F, 0.1F, 0.35F};
constexpr double kMinThickness = 0.01;  // m: flat shapes stay visible
constexpr double kPathLineWidth = 0.05;
constexpr double kPathHeight = 0.05;
// Robot k (in scene / plan order) has the colour the SVG and the HTML viewer give it.
Rgba robotRgba(std::size_t k) {
  const plan::Colour& c = plan::robotColour(k);
  return {c.r, c.g, c.b, 1.0F};
}

std_msgs::msg::ColorRGBA color(const Rgba& c) {
  std_msgs::msg::ColorRGBA out;
  out.r(c[0]);
  out.g(c[1]);
  out.b(c[2]);
  out.a(c[3]);
  return out;
}

// Numbers markers per namespace (RViz identifies a marker by (ns, id)).
class MarkerBuilder {
 public:
  explicit MarkerBuilder(const Stamping& stamping) : stamping_(stamping) {}
  vm::Marker make(const std::string& ns, std::int32_t type, const Rgba& rgba) {
    vm::Marker m;
    m.header().frame_id(stamping_.frame_id);
    m.header().stamp(rosTimeOfNanoseconds(stamping_.origin_ns));
    m.ns(ns);
    m.id(next_id_[ns]++);
    m.type(type);
    m.action(vm::Marker_Constants::ADD);
    m.color(color(rgba));
    m.pose().orientation().w(1.0);
    return m;
  }

 private:
  const Stamping& stamping_;
  std::map<std::string, std::int32_t> next_id_;
};

vm::Marker deleteAll(const Stamping& stamping) {
  vm::Marker m;
  m.header().frame_id(stamping.frame_id);
  m.header().stamp(rosTimeOfNanoseconds(stamping.origin_ns));
  m.action(vm::Marker_Constants::DELETEALL);
  m.pose().orientation().w(1.0);
  return m;
}

void setScale(vm::Marker& m, double x, double y, double z) {
  m.scale().x(x);
  m.scale().y(y);
  m.scale().z(z);
}

// The shapes of a body at `pose` (world frame), appended to `out`.
void addShapes(MarkerBuilder& builder, const std::string& ns, const std::string& body,
               const std::vector<geometry::Shape>& shapes, const geometry::Pose2& pose, const Rgba& rgba,
               vm::MarkerArray& out) {
  for (const geometry::Shape& shape : shapes) {
    std::int32_t type = vm::Marker_Constants::CUBE;
    switch (shape.kind) {
      case geometry::Shape::Kind::kBox:
        type = vm::Marker_Constants::CUBE;
        break;
      case geometry::Shape::Kind::kCylinder:
        type = vm::Marker_Constants::CYLINDER;
        break;
      case geometry::Shape::Kind::kSphere:
        type = vm::Marker_Constants::SPHERE;
        break;
      case geometry::Shape::Kind::kMesh:
        type = vm::Marker_Constants::MESH_RESOURCE;
        break;
      case geometry::Shape::Kind::kOcTree:
        continue;
    }
    vm::Marker m = builder.make(ns, type, rgba);
    m.text(body);
    geometry::Pose2 at = pose.compose({shape.offset.x, shape.offset.y, shape.offset.yaw});
    m.pose(toRosPose(at.x, at.y, shape.offset.z, at.yaw));
    switch (shape.kind) {
      case geometry::Shape::Kind::kBox:
        setScale(m, std::max(shape.size_x, kMinThickness), std::max(shape.size_y, kMinThickness),
                 std::max(shape.size_z, kMinThickness));
        break;
      case geometry::Shape::Kind::kCylinder:
        setScale(m, 2.0 * shape.size_x, 2.0 * shape.size_x, std::max(shape.size_z, kMinThickness));
        break;
      case geometry::Shape::Kind::kSphere:
        setScale(m, 2.0 * shape.size_x, 2.0 * shape.size_x, 2.0 * shape.size_x);
        break;
      default:  // mesh: per-axis scale, 0 = 1
        setScale(m, shape.size_x > 0 ? shape.size_x : 1.0, shape.size_y > 0 ? shape.size_y : 1.0,
                 shape.size_z > 0 ? shape.size_z : 1.0);
        m.mesh_resource("file://" + shape.file);
        break;
    }
    out.markers().push_back(std::move(m));
  }
}

void addArea(MarkerBuilder& builder, const std::string& ns, const std::string& name, double xmin, double xmax,
             double ymin, double ymax, const Rgba& rgba, vm::MarkerArray& out) {
  vm::Marker m = builder.make(ns, vm::Marker_Constants::CUBE, rgba);
  m.text(name);
  m.pose(toRosPose((xmin + xmax) / 2.0, (ymin + ymax) / 2.0, kMinThickness / 2.0, 0.0));
  setScale(m, std::max(xmax - xmin, kMinThickness), std::max(ymax - ymin, kMinThickness), kMinThickness);
  out.markers().push_back(std::move(m));
}

}  // namespace

vm::MarkerArray sceneMarkers(const geometry::Scene& scene, const Stamping& stamping) {
  vm::MarkerArray out;
  out.markers().push_back(deleteAll(stamping));
  MarkerBuilder builder(stamping);
  for (const auto& obstacle : scene.obstacles) {
    addShapes(builder, "obstacles", obstacle.name, obstacle.shapes, geometry::Pose2{}, kObstacleColor, out);
  }
  for (const auto& object : scene.objects) {
    addShapes(builder, "objects", object.name, object.shapes, object.initial, kObjectColor, out);
  }
  for (std::size_t i = 0; i < scene.robots.size(); ++i) {
    const auto& robot = scene.robots[i];
    addShapes(builder, "robots", robot.name, robot.shapes, robot.initial, robotRgba(i), out);
  }
  for (const auto& region : scene.regions) {
    addArea(builder, "regions", region.name, region.xmin, region.xmax, region.ymin, region.ymax, kRegionColor,
            out);
  }
  return out;
}

vm::MarkerArray planMarkers(const plan::PlanFile& plan, const std::vector<RobotPath>& paths,
                            const Stamping& stamping) {
  vm::MarkerArray out;
  out.markers().push_back(deleteAll(stamping));
  MarkerBuilder builder(stamping);
  std::vector<std::string> robots;  // the plan's robots in order: their colour index
  for (const auto& b : plan.bodies)
    if (b.kind == "robot") robots.push_back(b.name);
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const auto k =
        static_cast<std::size_t>(std::find(robots.begin(), robots.end(), paths[i].robot) - robots.begin());
    vm::Marker m = builder.make("paths", vm::Marker_Constants::LINE_STRIP, robotRgba(k));
    m.text(paths[i].robot);
    setScale(m, kPathLineWidth, 0.0, 0.0);  // LINE_STRIP: scale.x is the line width
    for (const TimedPose& p : paths[i].poses) {
      geometry_msgs::msg::Point point;
      point.x(p.x);
      point.y(p.y);
      point.z(kPathHeight);
      m.points().push_back(point);
    }
    out.markers().push_back(std::move(m));
  }
  for (const plan::BodyInfo& body : plan.bodies) {
    if (body.kind != "object") continue;
    addShapes(builder, "placements", body.name, body.shapes, body.final_pose, kPlacementColor, out);
  }
  for (const plan::GoalRegion& goal : plan.goals) {
    addArea(builder, "goals", goal.body, goal.xmin, goal.xmax, goal.ymin, goal.ymax, kGoalColor, out);
  }
  return out;
}

}  // namespace asymov::ros2::internal
