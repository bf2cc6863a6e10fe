// Tests of the install-relative data folders: a build tree falls back, an installed layout is found.
#include "asymov/core/data_paths.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "asymov/core/version.h"

namespace asymov {
namespace {

TEST(DataPaths, ExecutableDirectoryIsThisTestsFolder) {
  const std::string dir = executableDirectory();
  ASSERT_FALSE(dir.empty());
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(dir) / "core_test"));
}

TEST(DataPaths, BuildTreeBinaryFallsBackToTheSourceFolder) {
  // core_test runs from <build>/bin, and <build>/share/asymov/<x> does not exist.
  EXPECT_EQ(installedDataDirectory("no-such-folder-xyz", "/fallback"), "/fallback");
}

TEST(DataPaths, InstalledLayoutIsFoundBesideTheExecutable) {
  const std::filesystem::path share =
      std::filesystem::path(executableDirectory()).parent_path() / "share" / "asymov" / "data-paths-test";
  std::filesystem::create_directories(share);
  EXPECT_EQ(installedDataDirectory("data-paths-test", "/fallback"), share.lexically_normal().string());
  std::filesystem::remove_all(share);
}

TEST(Version, IsTheProjectVersion) {
  EXPECT_STRNE(kVersion, "");
  EXPECT_NE(std::string(kVersion).find('.'), std::string::npos);
}

}  // namespace
}  // namespace asymov
