// Unit tests of cleanStaleSharedMemory on a scratch directory: unlocked (zombie) files are removed,
// locked ones (a live process) and unrelated files are kept.
#include "asymov/transport/shm_cleanup.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace asymov::transport {
namespace {

namespace fs = std::filesystem;

void touch(const fs::path& p) { std::ofstream(p) << "x"; }

TEST(ShmCleanup, RemovesZombiesAndKeepsLiveAndForeignFiles) {
  fs::path dir = fs::temp_directory_path() / ("asymov_shm_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // A zombie segment (lock free), a live segment (lock held), a zombie port, an unrelated file.
  touch(dir / "fastrtps_0123456789abcdef");
  touch(dir / "fastrtps_0123456789abcdef_el");
  touch(dir / "fastrtps_fedcba9876543210");
  touch(dir / "fastrtps_fedcba9876543210_el");
  touch(dir / "fastrtps_port7411");
  touch(dir / "fastrtps_port7411_el");
  touch(dir / "sem.fastrtps_port7411_mutex");
  touch(dir / "unrelated_file");
  int held = ::open((dir / "fastrtps_fedcba9876543210_el").c_str(), O_RDWR);
  ASSERT_GE(held, 0);
  ASSERT_EQ(::flock(held, LOCK_SH), 0);

  // flock locks belong to the open file description: a lock from another description conflicts,
  // so the cleaner's exclusive try-lock fails on the held file.
  ShmCleanReport report = cleanStaleSharedMemory(dir.string());
  EXPECT_EQ(report.zombie_segments, 1u);
  EXPECT_EQ(report.zombie_ports, 1u);
  EXPECT_EQ(report.in_use, 1u);
  EXPECT_FALSE(fs::exists(dir / "fastrtps_0123456789abcdef"));
  EXPECT_FALSE(fs::exists(dir / "fastrtps_0123456789abcdef_el"));
  EXPECT_FALSE(fs::exists(dir / "fastrtps_port7411"));
  EXPECT_FALSE(fs::exists(dir / "sem.fastrtps_port7411_mutex"));
  EXPECT_TRUE(fs::exists(dir / "fastrtps_fedcba9876543210"));
  EXPECT_TRUE(fs::exists(dir / "fastrtps_fedcba9876543210_el"));
  EXPECT_TRUE(fs::exists(dir / "unrelated_file"));
  ::close(held);
  fs::remove_all(dir);
}

TEST(ShmCleanup, MissingDirectoryIsHarmless) {
  ShmCleanReport report = cleanStaleSharedMemory("/nonexistent/asymov/shm");
  EXPECT_EQ(report.zombie_segments + report.zombie_ports + report.in_use, 0u);
}

}  // namespace
}  // namespace asymov::transport
