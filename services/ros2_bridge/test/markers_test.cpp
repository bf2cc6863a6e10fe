// sceneMarkers / planMarkers: which RViz 2 primitives the scene and the plan become.
#include "internal/markers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "asymov/ros2/messages.h"
#include "internal/dds_conversions.h"

namespace asymov::ros2::internal {
namespace {

namespace vm = visualization_msgs::msg;

geometry::Shape box(double sx, double sy, double sz, geometry::Offset3 offset = {}) {
  geometry::Shape s;
  s.kind = geometry::Shape::Kind::kBox;
  s.size_x = sx;
  s.size_y = sy;
  s.size_z = sz;
  s.offset = offset;
  return s;
}

geometry::Scene smallScene() {
  geometry::Scene scene;
  scene.bounds = {0, 10, 0, 10};
  scene.obstacles.push_back({"wall", {box(0.2, 10, 1, {5, 5, 0.5, 0})}, ""});
  geometry::Shape cyl;
  cyl.kind = geometry::Shape::Kind::kCylinder;
  cyl.size_x = 0.3;
  cyl.size_z = 0.8;
  cyl.offset = {0, 0, 0.4, 0};
  geometry::ObjectModel barrel;
  barrel.name = "barrel";
  barrel.shapes = {cyl};
  barrel.initial = {2, 3, 0};
  scene.objects.push_back(barrel);
  geometry::RobotModel robot;
  robot.name = "f1";
  robot.shapes = {box(1.0, 0.6, 0.5, {0.5, 0, 0.25, 0})};  // centre 0.5 m ahead of the base
  robot.initial = {1, 1, M_PI / 2};
  scene.robots.push_back(robot);
  scene.regions.push_back({"goal", 7, 9, 1, 3});
  return scene;
}

TEST(SceneMarkers, ObstaclesObjectsRobotsRegionsInTheMapFrame) {
  auto markers = sceneMarkers(smallScene());
  ASSERT_EQ(markers.markers().size(), 5U);
  EXPECT_EQ(markers.markers()[0].action(), vm::Marker_Constants::DELETEALL);
  std::map<std::string, const vm::Marker*> by_ns;
  for (const auto& m : markers.markers()) {
    EXPECT_EQ(m.header().frame_id(), "map");
    by_ns[m.ns()] = &m;
  }
  const vm::Marker& wall = *by_ns.at("obstacles");
  EXPECT_EQ(wall.type(), vm::Marker_Constants::CUBE);
  EXPECT_DOUBLE_EQ(wall.scale().y(), 10.0);
  EXPECT_DOUBLE_EQ(wall.pose().position().z(), 0.5);
  const vm::Marker& barrel = *by_ns.at("objects");
  EXPECT_EQ(barrel.type(), vm::Marker_Constants::CYLINDER);
  EXPECT_DOUBLE_EQ(barrel.scale().x(), 0.6);  // diameter
  EXPECT_DOUBLE_EQ(barrel.pose().position().x(), 2.0);
  const vm::Marker& robot = *by_ns.at("robots");
  // The robot faces +y: its box centre is 0.5 m along +y from the base.
  EXPECT_NEAR(robot.pose().position().x(), 1.0, 1e-12);
  EXPECT_NEAR(robot.pose().position().y(), 1.5, 1e-12);
  EXPECT_NEAR(yawOf(robot.pose().orientation()), M_PI / 2, 1e-12);
  const vm::Marker& goal = *by_ns.at("regions");
  EXPECT_EQ(goal.type(), vm::Marker_Constants::CUBE);
  EXPECT_DOUBLE_EQ(goal.pose().position().x(), 8.0);
  EXPECT_DOUBLE_EQ(goal.scale().x(), 2.0);
  EXPECT_LT(goal.color().a(), 1.0F);
}

TEST(PlanMarkers, LineStripPerRobotPlacementsAndGoals) {
  plan::PlanFile plan;
  plan::BodyInfo crate{"crate", "object", {box(0.5, 0.5, 0.5, {0, 0, 0.25, 0})}, {1, 1, 0}, {8, 2, 0}};
  plan.bodies = {crate};
  plan.goals.push_back({"crate", 7, 9, 1, 3});
  std::vector<RobotPath> paths{{"f1", {{0, 0, 0, 0}, {1, 1, 0, 0}, {2, 2, 1, 0}}}, {"f2", {{0, 5, 5, 0}}}};
  auto markers = planMarkers(plan, paths);
  ASSERT_EQ(markers.markers().size(), 5U);
  EXPECT_EQ(markers.markers()[0].action(), vm::Marker_Constants::DELETEALL);
  const auto& f1 = markers.markers()[1];
  EXPECT_EQ(f1.ns(), "paths");
  EXPECT_EQ(f1.type(), vm::Marker_Constants::LINE_STRIP);
  EXPECT_EQ(f1.text(), "f1");
  ASSERT_EQ(f1.points().size(), 3U);
  EXPECT_DOUBLE_EQ(f1.points()[2].x(), 2.0);
  EXPECT_GT(f1.scale().x(), 0.0);
  EXPECT_NE(markers.markers()[2].id(), f1.id());  // same ns, distinct ids
  EXPECT_EQ(markers.markers()[3].ns(), "placements");
  EXPECT_DOUBLE_EQ(markers.markers()[3].pose().position().x(), 8.0);
  EXPECT_EQ(markers.markers()[4].ns(), "goals");
}

}  // namespace
}  // namespace asymov::ros2::internal
