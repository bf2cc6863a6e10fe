// Test scenes for the roadmap tests.
#include "test_scenes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace asymov::roadmap::testing {

geometry::Shape box(double sx, double sy, double sz, double x, double y, double z, std::string part) {
  geometry::Shape s;
  s.kind = geometry::Shape::Kind::kBox;
  s.size_x = sx;
  s.size_y = sy;
  s.size_z = sz;
  s.offset = {x, y, z, 0.0};
  s.part = std::move(part);
  return s;
}

namespace {

void addRobotAndObject(geometry::Scene& scene, geometry::Steering steering) {
  geometry::RobotModel r;
  r.name = "r";
  r.shapes = {box(0.8, 0.5, 1.5, 0.0, 0.0, 0.75), box(0.6, 0.3, 0.1, 0.7, 0.0, 0.05, "forks")};
  r.steering = steering;
  r.turning_radius = 1.0;
  r.max_speed = 1.0;
  r.max_yaw_rate = 1.0;
  r.initial = {1.0, 1.0, 0.0};
  scene.robots.push_back(r);
  geometry::ObjectModel o;
  o.name = "o";
  o.shapes = {box(0.6, 0.6, 0.5, 0.0, 0.0, 0.25)};
  o.initial = {3.0, 1.0, 0.0};
  scene.objects.push_back(o);
  // Aggregate initialisation (not string assignment: GCC 12 -Wrestrict false positive at -O3).
  geometry::GraspModel g{std::string("r"), std::string("o"), {0.75, 0.0, 0.0}, true, {std::string("forks")}};
  scene.grasps.push_back(g);
}

}  // namespace

geometry::Scene openRoom(geometry::Steering steering) {
  geometry::Scene scene;
  scene.bounds = {0.0, 10.0, 0.0, 10.0};
  geometry::ObstacleModel pillar;
  pillar.name = "pillar";
  pillar.shapes = {box(1.0, 1.0, 2.0, 8.0, 8.0, 1.0)};
  scene.obstacles.push_back(pillar);
  addRobotAndObject(scene, steering);
  return scene;
}

geometry::Scene twoRooms(geometry::Steering steering) {
  geometry::Scene scene;
  scene.bounds = {0.0, 12.0, 0.0, 6.0};
  geometry::ObstacleModel wall;
  wall.name = "wall";
  wall.shapes = {box(0.2, 2.4, 2.5, 6.0, 1.2, 1.25), box(0.2, 2.4, 2.5, 6.0, 4.8, 1.25)};
  scene.obstacles.push_back(wall);
  addRobotAndObject(scene, steering);
  return scene;
}

std::shared_ptr<const geometry::CollisionWorld> makeWorld(const geometry::Scene& scene) {
  auto world = geometry::CollisionWorld::create(scene);
  EXPECT_TRUE(world.isOk()) << world.status().toString();
  return world.isOk() ? *world : nullptr;
}

RoadmapSettings settingsFor(const geometry::Scene& scene, const std::string& robot, std::uint64_t seed) {
  RoadmapSettings s;
  s.seed = seed;
  const auto* model = scene.robot(robot);
  s.steering = model->steering;
  s.turning_radius = model->turning_radius;
  return s;
}

::testing::AssertionResult pathValid(const Roadmap& roadmap, const Path& path,
                                     std::span<const geometry::PlacedBody> others, bool allow_overlap) {
  const auto& world = roadmap.world();
  const double step = roadmap.settings().resolution + 1e-9;
  for (std::size_t i = 0; i < path.waypoints.size(); ++i) {
    const Pose2& p = path.waypoints[i];
    if (!world.isValid(roadmap.body(), p, others, allow_overlap))
      return ::testing::AssertionFailure()
             << "waypoint " << i << " (" << p.x << ", " << p.y << ", " << p.yaw << ") is in collision";
    if (i > 0) {
      const Pose2& q = path.waypoints[i - 1];
      if (geometry::distance(p, q) > step)
        return ::testing::AssertionFailure()
               << "waypoints " << i - 1 << " and " << i << " are " << geometry::distance(p, q) << " m apart";
      if (geometry::angleDistance(p, q) > kOneDegree + 1e-9)
        return ::testing::AssertionFailure() << "waypoints " << i - 1 << " and " << i << " differ by "
                                             << geometry::angleDistance(p, q) << " rad";
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace asymov::roadmap::testing
