// B6 generator: same seed -> same files, different seed -> different, every size of the series loads,
// bad sizes are refused; the generated instance goes through `asymov plan` (not an input error); the
// B7 OctoMap maker marks the walls and leaves the rooms free.
#include "bench_gen.h"

#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "asymov/core/diagnostics.h"
#include "asymov/geometry/scene_loader.h"
#include "bench_test_files.h"

namespace asymov::coordinator {
namespace {

using bench_test::run;
using bench_test::slurp;
using bench_test::tempDir;

TEST(BenchGen, SameSeedSameInstanceOtherSeedOther) {
  WarehouseSpec spec{4, 2, 8, 7};
  auto a = generateWarehouse(spec);
  auto b = generateWarehouse(spec);
  ASSERT_TRUE(a.isOk()) << a.status().toString();
  ASSERT_TRUE(b.isOk());
  EXPECT_EQ(a->scene_yaml, b->scene_yaml);
  EXPECT_EQ(a->problem, b->problem);
  EXPECT_EQ(a->domain, b->domain);
  spec.seed = 8;
  auto c = generateWarehouse(spec);
  ASSERT_TRUE(c.isOk());
  EXPECT_NE(a->scene_yaml, c->scene_yaml);
}

TEST(BenchGen, EverySizeOfTheSeriesLoadsWithItsBodiesAndGoals) {
  const int sizes[][3] = {{1, 2, 2}, {2, 4, 2}, {2, 8, 4}, {4, 12, 4}, {4, 16, 6}, {8, 32, 9}};
  for (const auto& s : sizes) {
    WarehouseSpec spec{s[2], s[0], s[1], 3};
    auto instance = generateWarehouse(spec);
    ASSERT_TRUE(instance.isOk()) << instance.status().toString();
    Diagnostics diagnostics;
    auto scene = geometry::loadSceneFromString(instance->scene_yaml, "gen.yaml", diagnostics);
    ASSERT_TRUE(scene.isOk()) << diagnostics.toString();
    EXPECT_EQ(scene->robots.size(), static_cast<std::size_t>(s[0]));
    EXPECT_EQ(scene->objects.size(), static_cast<std::size_t>(s[1]));
    EXPECT_EQ(scene->regions.size(), static_cast<std::size_t>(s[1]));
    EXPECT_EQ(scene->grasps.size(), static_cast<std::size_t>(s[0] * s[1]));
    // Robots alternate F1 (0.8 m wide body) and F2 (1.3 m).
    EXPECT_DOUBLE_EQ(scene->robots[0].shapes[0].size_y, 0.8);
    if (s[0] > 1) {
      EXPECT_DOUBLE_EQ(scene->robots[1].shapes[0].size_y, 1.3);
    }
    // Each box has a goal (on bJ p_goal-bJ_bJ).
    EXPECT_NE(instance->problem.find("(on b" + std::to_string(s[1]) + " p_goal-b" + std::to_string(s[1])),
              std::string::npos);
  }
}

TEST(BenchGen, RefusesBadSizes) {
  EXPECT_FALSE(generateWarehouse({0, 1, 1, 1}).isOk());
  EXPECT_FALSE(generateWarehouse({2, 1, 9, 1}).isOk());  // more than 4 boxes per room
  EXPECT_FALSE(generateWarehouse({2, 0, 2, 1}).isOk());
}

TEST(BenchGenCli, ReproducibleFilesAndTheInstancePlans) {
  const std::string a = tempDir("a"), b = tempDir("b");
  const std::string gen = std::string(ASYMOV_BIN) + " bench-gen --rooms 2 --robots 2 --boxes 4 --seed 5 -o ";
  ASSERT_EQ(run(gen + a + " > /dev/null"), 0);
  ASSERT_EQ(run(gen + b + " > /dev/null"), 0);
  for (const char* f : {"/scene.yaml", "/domain.pddl", "/problem.pddl"}) {
    const std::string text = slurp(a + f);
    EXPECT_FALSE(text.empty()) << f;
    EXPECT_EQ(text, slurp(b + f)) << f;
  }
  const int rc = run(std::string(ASYMOV_BIN) + " plan " + a + "/scene.yaml " + a + "/domain.pddl " + a +
                     "/problem.pddl -o " + a + "/plan.json --time-limit 1 --quiet > /dev/null 2>&1");
  EXPECT_TRUE(rc == 0 || rc == 20 || rc == 11) << "exit code " << rc;
  EXPECT_EQ(run(std::string(ASYMOV_BIN) + " bench-gen --rooms 0 -o " + a + " 2> /dev/null"), 30);
  std::filesystem::remove_all(a);
  std::filesystem::remove_all(b);
}

TEST(BenchOctomap, WallsOccupiedRoomsFree) {
  const std::string dir = tempDir("oct");
  std::filesystem::create_directories(dir);
  const std::string bt = dir + "/b1.bt";
  std::size_t voxels = 0;
  auto st = writeSceneOctomap(std::string(ASYMOV_SOURCE_DIR) + "/problems/b1/scene.yaml", bt, 0.05, &voxels);
  ASSERT_TRUE(st.isOk()) << st.toString();
  EXPECT_GT(voxels, 10000u);
  octomap::OcTree tree(bt);
  auto occupied = [&](double x, double y, double z) {
    const auto* n = tree.search(x, y, z);
    return n != nullptr && tree.isNodeOccupied(n);
  };
  EXPECT_DOUBLE_EQ(tree.getResolution(), 0.05);
  EXPECT_TRUE(occupied(9.925, 2.0, 1.0));   // face of the middle wall
  EXPECT_TRUE(occupied(3.0, 8.5, 1.825));   // underside of the beam
  EXPECT_TRUE(occupied(16.075, 0.5, 0.5));  // alcove wall
  EXPECT_FALSE(occupied(5.0, 5.0, 1.0));    // middle of room A
  EXPECT_FALSE(occupied(10.0, 5.0, 1.0));   // the door opening
  EXPECT_FALSE(writeSceneOctomap(dir + "/missing.yaml", bt, 0.05).isOk());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace asymov::coordinator
