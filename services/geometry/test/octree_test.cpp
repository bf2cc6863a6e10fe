// OctoMap obstacles through fcl::OcTree: a small octomap built in the test (a 1 m voxel block),
// written as .bt and .ot, loaded through the scene file and checked against boxes.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/octomap_builder.h"
#include "asymov/geometry/scene_loader.h"
#include "test_scenes.h"

namespace asymov::geometry {
namespace {

namespace fs = std::filesystem;

class OcTreeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("asymov_octree_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    // Occupied voxels (5 cm) exactly covering x, y in [2, 3], z in [0, 1].
    octomap::OcTree tree(0.05);
    for (int i = 0; i < 20; ++i) {
      for (int j = 0; j < 20; ++j) {
        for (int k = 0; k < 20; ++k) {
          tree.updateNode(octomap::point3d(2.025f + 0.05f * i, 2.025f + 0.05f * j, 0.025f + 0.05f * k), true);
        }
      }
    }
    tree.updateInnerOccupancy();
    ASSERT_TRUE(tree.writeBinary((dir_ / "block.bt").string()));
    ASSERT_TRUE(tree.write((dir_ / "block.ot").string()));
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::shared_ptr<const CollisionWorld> loadWith(const std::string& file) {
    const std::string yaml =
        "bounds: {x: [0, 6], y: [0, 6]}\n"
        "obstacles:\n"
        "  - name: map\n"
        "    shapes: [{octomap: " +
        file +
        "}]\n"
        "robots:\n"
        "  - name: cube\n"
        "    initial: [1, 1, 0]\n"
        "    shapes: [{box: [1, 1, 1]}]\n";
    const fs::path scene_file = dir_ / "scene.yaml";
    std::ofstream(scene_file) << yaml;
    Diagnostics d;
    auto scene = loadScene(scene_file.string(), d);
    EXPECT_TRUE(scene.isOk()) << d.toString();
    if (!scene.isOk()) return nullptr;
    EXPECT_EQ(scene->obstacles[0].shapes[0].kind, Shape::Kind::kOcTree);
    EXPECT_EQ(scene->obstacles[0].shapes[0].file, (dir_ / file).string());
    auto world = CollisionWorld::create(*scene);
    EXPECT_TRUE(world.isOk()) << world.status().toString();
    return world.isOk() ? *world : nullptr;
  }

  void checkBlock(const CollisionWorld& world) {
    const BodyId cube = world.robotBody("cube");
    EXPECT_TRUE(world.isStaticValid(cube, {1.0, 1.0, 0}));
    EXPECT_TRUE(world.isStaticValid(cube, {1.44, 2.5, 0}));   // 6 cm from the block's face x = 2
    EXPECT_FALSE(world.isStaticValid(cube, {1.53, 2.5, 0}));  // 3 cm into it
    EXPECT_FALSE(world.isStaticValid(cube, {2.5, 2.5, 0.3}));
    EXPECT_TRUE(world.isStaticValid(cube, {2.5, 3.56, 0}));
    EXPECT_FALSE(world.isStaticValid(cube, {2.5, 3.47, 0}));
    // Rotated by 45 degrees the cube reaches 0.707 from its centre.
    EXPECT_TRUE(world.isStaticValid(cube, {2.0 - 0.71 - 0.03, 2.5, M_PI / 4}));
    EXPECT_FALSE(world.isStaticValid(cube, {2.0 - 0.71 + 0.05, 2.5, M_PI / 4}));
    EXPECT_EQ(world.staticCollisions(cube, {2.5, 2.5, 0}), std::vector<std::string>{"map"});
    EXPECT_NEAR(world.staticClearance(cube, {1.0, 2.5, 0}), 0.5, 0.03);
  }

  fs::path dir_;
};

TEST_F(OcTreeTest, BinaryOctomapCollidesLikeTheBlock) {
  auto world = loadWith("block.bt");
  ASSERT_NE(world, nullptr);
  checkBlock(*world);
}

TEST_F(OcTreeTest, FullOctomapFileToo) {
  auto world = loadWith("block.ot");
  ASSERT_NE(world, nullptr);
  checkBlock(*world);
}

TEST_F(OcTreeTest, OctomapAsAConditionalObstacleBody) {
  Scene s;
  s.bounds = {0, 6, 0, 6};
  Shape map;
  map.kind = Shape::Kind::kOcTree;
  map.file = (dir_ / "block.bt").string();
  s.obstacles.push_back({"map", {map}, "(cleared map)"});
  RobotModel r;
  r.name = "cube";
  r.shapes = {testing::box(1, 1, 1)};
  s.robots.push_back(r);
  auto world = CollisionWorld::create(s);
  ASSERT_TRUE(world.isOk()) << world.status().toString();
  const BodyId cube = (*world)->robotBody("cube"), body = (*world)->obstacleBody("map");
  EXPECT_TRUE((*world)->isStaticValid(cube, {2.5, 2.5, 0}));  // not static
  EXPECT_TRUE((*world)->collide(cube, {2.5, 2.5, 0}, body, {}));
  EXPECT_FALSE((*world)->collide(cube, {1.4, 2.5, 0}, body, {}));
}

TEST_F(OcTreeTest, CorruptOctomapIsReported) {
  std::ofstream(dir_ / "bad.bt") << "not an octomap";
  const std::string yaml =
      "bounds: {x: [0, 6], y: [0, 6]}\nobstacles:\n  - name: map\n    shapes: [{octomap: bad.bt}]\n"
      "robots:\n  - name: cube\n    initial: [1, 1, 0]\n    shapes: [{box: [1, 1, 1]}]\n";
  Diagnostics d;
  auto scene = loadSceneFromString(yaml, (dir_ / "scene.yaml").string(), d);
  ASSERT_FALSE(scene.isOk());
  ASSERT_GE(d.size(), 1u);
  EXPECT_EQ(d.items()[0].line, 4);
  EXPECT_NE(d.items()[0].message.find("cannot read OctoMap"), std::string::npos) << d.toString();
}

// B7's construction: B1's obstacles sampled into a 5 cm OctoMap must agree with the primitives for
// F1: whatever collides with the primitives collides with the map (the voxels cover every surface),
// and whatever is farther than one voxel diagonal from them is free in the map.
TEST_F(OcTreeTest, OctoMapOfB1AgreesWithItsPrimitives) {
  Diagnostics d;
  auto b1 = loadScene(std::string(ASYMOV_PROBLEMS_DIR) + "/b1/scene.yaml", d);
  ASSERT_TRUE(b1.isOk()) << d.toString();
  auto tree = buildOctoMap(*b1);
  ASSERT_TRUE(tree.isOk()) << tree.status().toString();
  const std::string file = (dir_ / "b7.bt").string();
  ASSERT_TRUE(writeOctoMap(**tree, file).isOk());
  Scene mapped = *b1;
  Shape map;
  map.kind = Shape::Kind::kOcTree;
  map.file = file;
  mapped.obstacles = {{"environment", {map}, ""}};
  auto exact = *CollisionWorld::create(*b1);
  auto voxels_or = CollisionWorld::create(mapped);
  ASSERT_TRUE(voxels_or.isOk()) << voxels_or.status().toString();
  auto voxels = *voxels_or;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(0.5, 19.5), uy(0.5, 9.5), uyaw(-M_PI, M_PI);
  int colliding = 0, free = 0;
  for (const char* robot : {"f1", "f2"}) {
    const BodyId e = exact->robotBody(robot), v = voxels->robotBody(robot);
    for (int i = 0; i < 300; ++i) {
      const Pose2 p{ux(rng), uy(rng), uyaw(rng)};
      if (!exact->insideBounds(e, p)) continue;
      if (!exact->isStaticValid(e, p)) {
        ++colliding;
        EXPECT_FALSE(voxels->isStaticValid(v, p)) << robot << " " << p.x << " " << p.y << " " << p.yaw;
      } else if (exact->staticClearance(e, p) > 0.09) {
        ++free;
        EXPECT_TRUE(voxels->isStaticValid(v, p)) << robot << " " << p.x << " " << p.y << " " << p.yaw;
      }
    }
  }
  EXPECT_GT(colliding, 50);
  EXPECT_GT(free, 50);
  Scene with_mesh = *b1;
  with_mesh.obstacles.push_back({"m", {map}, ""});
  EXPECT_FALSE(buildOctoMap(with_mesh).isOk());
}

}  // namespace
}  // namespace asymov::geometry
