// sceneFilesOf / writeSceneFiles: a scene copied elsewhere with the files it reads loads the same.
#include "asymov/geometry/scene_files.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "asymov/core/diagnostics.h"
#include "asymov/geometry/scene_loader.h"

namespace asymov::geometry {
namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(SceneFiles, AnOctomapSceneCopiedWithItsFilesLoadsTheSameElsewhere) {
  const fs::path b7 = fs::path(ASYMOV_PROBLEMS_DIR) / "b7";
  Diagnostics diagnostics;
  auto scene = loadScene((b7 / "scene.yaml").string(), diagnostics);
  ASSERT_TRUE(scene.isOk()) << diagnostics.toString();
  auto files = sceneFilesOf(*scene);
  ASSERT_TRUE(files.isOk()) << files.status().toString();
  ASSERT_EQ(files->size(), 1u);
  EXPECT_EQ((*files)[0].name, "b1-environment.bt");
  EXPECT_EQ((*files)[0].bytes, slurp(b7 / "b1-environment.bt"));  // binary, byte for byte

  const fs::path copy = fs::temp_directory_path() / ("asymov-scene-files-" + std::to_string(::getpid()));
  fs::remove_all(copy);
  ASSERT_TRUE(writeSceneFiles(copy / "sub", *files).isOk());
  Diagnostics again;
  auto copied = loadSceneFromString(slurp(b7 / "scene.yaml"), (copy / "sub" / "scene.yaml").string(), again);
  ASSERT_TRUE(copied.isOk()) << again.toString();
  ASSERT_EQ(copied->obstacles.size(), scene->obstacles.size());
  const auto& shape = copied->obstacles.front().shapes.front();
  EXPECT_EQ(shape.file, (copy / "sub" / "b1-environment.bt").string());
  fs::remove_all(copy);
}

TEST(SceneFiles, PrimitiveScenesNeedNoFiles) {
  Diagnostics diagnostics;
  auto scene = loadScene((fs::path(ASYMOV_PROBLEMS_DIR) / "b1" / "scene.yaml").string(), diagnostics);
  ASSERT_TRUE(scene.isOk()) << diagnostics.toString();
  auto files = sceneFilesOf(*scene);
  ASSERT_TRUE(files.isOk());
  EXPECT_TRUE(files->empty());
}

TEST(SceneFiles, NamesOutsideTheFolderAreRefused) {
  EXPECT_TRUE(checkSceneFileName("maps/floor.bt").isOk());
  for (const char* bad : {"", "/etc/passwd", "../x.bt", "a/../../x.bt", "./x.bt"}) {
    EXPECT_EQ(checkSceneFileName(bad).code(), StatusCode::kInvalidArgument) << bad;
  }
  const fs::path folder =
      fs::temp_directory_path() / ("asymov-scene-files-bad-" + std::to_string(::getpid()));
  Status st = writeSceneFiles(folder, {{"../escaped.bt", "x"}});
  EXPECT_EQ(st.code(), StatusCode::kInvalidArgument);
  EXPECT_FALSE(fs::exists(folder.parent_path() / "escaped.bt"));
  fs::remove_all(folder);
}

}  // namespace
}  // namespace asymov::geometry
