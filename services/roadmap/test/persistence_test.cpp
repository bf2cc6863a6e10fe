// Tests of roadmap persistence: round trip, reproducible growth after reload, stale and corrupt files.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "asymov/roadmap/roadmap.h"
#include "test_scenes.h"

namespace asymov::roadmap {
namespace {

using testing::makeWorld;
using testing::settingsFor;
using testing::twoRooms;

class PersistenceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scene_ = twoRooms();
    world_ = makeWorld(scene_);
    body_ = world_->robotBody("r");
    settings_ = settingsFor(scene_, "r", 9);
    path_ = (std::filesystem::temp_directory_path() /
             ("asymov_roadmap_" + std::to_string(::getpid()) + "_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".rm"))
                .string();
  }
  void TearDown() override { std::filesystem::remove(path_); }

  void writeBytes(const std::string& bytes) {
    std::ofstream f(path_, std::ios::binary | std::ios::trunc);
    f << bytes;
  }
  std::string readBytes() {
    std::ifstream f(path_, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
  }

  geometry::Scene scene_;
  std::shared_ptr<const geometry::CollisionWorld> world_;
  BodyId body_ = 0;
  RoadmapSettings settings_;
  std::string path_;
};

TEST_F(PersistenceTest, RoundTripKeepsTheGraphAndGrowthContinuesReproducibly) {
  Roadmap original(world_, body_, RoadmapType::kTransit, settings_);
  original.extend(80, Deadline::never());
  ASSERT_TRUE(original.save(path_).isOk());
  auto loaded = Roadmap::load(path_, world_, body_, RoadmapType::kTransit, settings_);
  ASSERT_TRUE(loaded.isOk()) << loaded.status().toString();
  Roadmap& copy = **loaded;
  ASSERT_EQ(copy.numNodes(), original.numNodes());
  ASSERT_EQ(copy.numEdges(), original.numEdges());
  EXPECT_EQ(copy.numComponents(), original.numComponents());
  for (NodeId n = 0; n < static_cast<NodeId>(copy.numNodes()); ++n) EXPECT_EQ(copy.node(n), original.node(n));
  for (std::size_t e = 0; e < copy.numEdges(); ++e) {
    EXPECT_EQ(copy.edges()[e].a, original.edges()[e].a);
    EXPECT_EQ(copy.edges()[e].b, original.edges()[e].b);
    EXPECT_EQ(copy.edges()[e].length, original.edges()[e].length);
  }
  // Learning survives the restart: both continue with the same samples.
  original.extend(20, Deadline::never());
  copy.extend(20, Deadline::never());
  ASSERT_EQ(copy.numNodes(), original.numNodes());
  for (NodeId n = 0; n < static_cast<NodeId>(copy.numNodes()); ++n) EXPECT_EQ(copy.node(n), original.node(n));
}

TEST_F(PersistenceTest, OtherSettingsMakeTheFileStale) {
  Roadmap original(world_, body_, RoadmapType::kTransit, settings_);
  original.extend(20, Deadline::never());
  ASSERT_TRUE(original.save(path_).isOk());
  auto other = settings_;
  other.connection_radius = 2.5;
  auto loaded = Roadmap::load(path_, world_, body_, RoadmapType::kTransit, other);
  ASSERT_FALSE(loaded.isOk());
  EXPECT_EQ(loaded.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_NE(loaded.status().message().find("stale"), std::string::npos) << loaded.status().message();
  // Another body, another roadmap type: stale as well.
  EXPECT_EQ(Roadmap::load(path_, world_, world_->composedBody("r", "o"), RoadmapType::kTransit, settings_)
                .status()
                .code(),
            StatusCode::kFailedPrecondition);
  EXPECT_EQ(Roadmap::load(path_, world_, body_, RoadmapType::kTransfer, settings_).status().code(),
            StatusCode::kFailedPrecondition);
}

TEST_F(PersistenceTest, ChangedSceneGeometryMakesTheFileStale) {
  Roadmap original(world_, body_, RoadmapType::kTransit, settings_);
  original.extend(20, Deadline::never());
  ASSERT_TRUE(original.save(path_).isOk());
  auto moved = scene_;
  moved.obstacles[0].shapes[0].offset.y += 0.5;  // the wall moved: the roadmap is no longer valid
  const auto other_world = makeWorld(moved);
  auto loaded =
      Roadmap::load(path_, other_world, other_world->robotBody("r"), RoadmapType::kTransit, settings_);
  ASSERT_FALSE(loaded.isOk());
  EXPECT_EQ(loaded.status().code(), StatusCode::kFailedPrecondition);
}

TEST_F(PersistenceTest, CorruptTruncatedOrForeignFilesAreRejected) {
  Roadmap original(world_, body_, RoadmapType::kTransit, settings_);
  original.extend(20, Deadline::never());
  ASSERT_TRUE(original.save(path_).isOk());
  const std::string good = readBytes();
  ASSERT_GT(good.size(), 100u);

  std::string flipped = good;
  flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x10);
  writeBytes(flipped);
  auto r1 = Roadmap::load(path_, world_, body_, RoadmapType::kTransit, settings_);
  ASSERT_FALSE(r1.isOk());
  EXPECT_EQ(r1.status().code(), StatusCode::kDataLoss);
  EXPECT_NE(r1.status().message().find(path_), std::string::npos);

  writeBytes(good.substr(0, good.size() - 13));
  EXPECT_EQ(Roadmap::load(path_, world_, body_, RoadmapType::kTransit, settings_).status().code(),
            StatusCode::kDataLoss);

  writeBytes("nodes: 3\nthis is not a roadmap\n");
  EXPECT_EQ(Roadmap::load(path_, world_, body_, RoadmapType::kTransit, settings_).status().code(),
            StatusCode::kDataLoss);

  writeBytes("");
  EXPECT_EQ(Roadmap::load(path_, world_, body_, RoadmapType::kTransit, settings_).status().code(),
            StatusCode::kDataLoss);

  std::filesystem::remove(path_);
  EXPECT_EQ(Roadmap::load(path_, world_, body_, RoadmapType::kTransit, settings_).status().code(),
            StatusCode::kNotFound);
}

}  // namespace
}  // namespace asymov::roadmap
