// The validator with obstacles given as files: an OctoMap (.bt) and an OBJ mesh, built in the test.
#include <gtest/gtest.h>
#include <octomap/octomap.h>

#include <filesystem>
#include <fstream>

#include "asymov/plan/plan_svg.h"
#include "asymov/plan/plan_validator.h"
#include "plan_fixture.h"

namespace asymov::plan {
namespace {

std::string tempPath(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("asymov_plan_shapes_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// A wall of 5 cm voxels: x in [4.9, 5.1], y in [4.5, 8], z in [0, 1].
std::string writeWallOctomap() {
  octomap::OcTree tree(0.05);
  for (double x = 4.925; x < 5.1; x += 0.05)
    for (double y = 4.525; y < 8.0; y += 0.05)
      for (double z = 0.025; z < 1.0; z += 0.05)
        tree.updateNode(octomap::point3d(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)),
                        true);
  tree.updateInnerOccupancy();
  const std::string path = tempPath("wall.bt");
  EXPECT_TRUE(tree.writeBinary(path));
  return path;
}

// A 0.4 m cube centred at (cx, cy, 0.2) as a Wavefront OBJ file.
std::string writeCubeObj(double cx, double cy) {
  const std::string path = tempPath("cube.obj");
  std::ofstream out(path);
  for (int i = 0; i < 8; ++i)
    out << "v " << cx + ((i & 1) ? 0.2 : -0.2) << " " << cy + ((i & 2) ? 0.2 : -0.2) << " "
        << ((i & 4) ? 0.4 : 0.0) << "\n";
  out << "f 1 2 4 3\nf 5 6 8 7\nf 1 2 6 5\nf 3 4 8 7\nf 1 3 7 5\nf 2 4 8 6\n";
  return path;
}

ValidationOptions geometryOnly() {
  ValidationOptions o;
  o.check_symbolic = false;
  return o;
}

TEST(PlanFileShapesTest, OctomapObstacleBlocksOnlyWhereItIs) {
  PlanFile plan = testing::makeCrossingPlan(false);  // r1 along y = 3.5 (clear), r2 down x = 5 (hits)
  geometry::Shape map;
  map.kind = geometry::Shape::Kind::kOcTree;
  map.file = writeWallOctomap();
  plan.obstacles.push_back({"octomap-wall", {map}, ""});
  auto report = validatePlan(plan, geometryOnly());
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(report.toString().find("action 1 (goto r2 c d): r2 collides with obstacle octomap-wall") !=
              std::string::npos)
      << report.toString();
  EXPECT_TRUE(report.toString().find("action 0") == std::string::npos) << report.toString();
  // The SVG draws the occupied cells.
  const std::string svg = renderPlanSvg(plan);
  EXPECT_GT(std::count(svg.begin(), svg.end(), '\n'), 50);
}

TEST(PlanFileShapesTest, MeshObstacleIsCollisionChecked) {
  PlanFile plan = testing::makeCrossingPlan(false);
  geometry::Shape cube;
  cube.kind = geometry::Shape::Kind::kMesh;
  cube.file = writeCubeObj(6.5, 3.5);  // on r1's way
  plan.obstacles.push_back({"cube", {cube}, ""});
  auto report = validatePlan(plan, geometryOnly());
  EXPECT_TRUE(report.toString().find("r1 collides with obstacle cube") != std::string::npos)
      << report.toString();
  plan.obstacles.back().shapes[0].file = writeCubeObj(6.5, 6.5);  // out of everybody's way
  EXPECT_TRUE(validatePlan(plan, geometryOnly()).valid);
  plan.obstacles.back().shapes[0].file = tempPath("cube.ply");
  std::ofstream(plan.obstacles.back().shapes[0].file) << "ply\n";
  EXPECT_TRUE(validatePlan(plan, geometryOnly()).toString().find("unsupported mesh format '.ply'") !=
              std::string::npos);
}

}  // namespace
}  // namespace asymov::plan
