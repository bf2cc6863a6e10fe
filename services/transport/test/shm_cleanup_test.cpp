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
  ShmCleanReport report = cleanStaleSharedMemory(dir.string(), std::chrono::seconds(0));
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

TEST(ShmCleanup, PortsWithOnlyASharedLockOrNoneAndOrphanMutexesAreRemoved) {
  fs::path dir = fs::temp_directory_path() / ("asymov_shm_ports_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  touch(dir / "fastrtps_port10150");
  touch(dir / "fastrtps_port10150_sl");  // a shared lock nobody holds
  touch(dir / "fastrtps_port18662");     // no lock file at all
  touch(dir / "sem.fastrtps_port18662_mutex");
  touch(dir / "sem.fastrtps_port7777_mutex");  // its port is gone
  touch(dir / "fastrtps_port7412");
  touch(dir / "fastrtps_port7412_sl");  // held: a live listener
  int held = ::open((dir / "fastrtps_port7412_sl").c_str(), O_RDWR);
  ASSERT_GE(held, 0);
  ASSERT_EQ(::flock(held, LOCK_SH), 0);
  ShmCleanReport report = cleanStaleSharedMemory(dir.string(), std::chrono::seconds(0));
  EXPECT_EQ(report.zombie_ports, 2u);
  EXPECT_EQ(report.orphan_mutexes, 1u);
  EXPECT_EQ(report.in_use, 1u);
  EXPECT_FALSE(fs::exists(dir / "fastrtps_port10150"));
  EXPECT_FALSE(fs::exists(dir / "fastrtps_port10150_sl"));
  EXPECT_FALSE(fs::exists(dir / "fastrtps_port18662"));
  EXPECT_FALSE(fs::exists(dir / "sem.fastrtps_port18662_mutex"));
  EXPECT_FALSE(fs::exists(dir / "sem.fastrtps_port7777_mutex"));
  EXPECT_TRUE(fs::exists(dir / "fastrtps_port7412"));
  EXPECT_TRUE(fs::exists(dir / "fastrtps_port7412_sl"));
  ::close(held);
  fs::remove_all(dir);
}

TEST(ShmCleanup, NewFilesAreLeftToTheProcessCreatingThem) {
  // A starting participant creates its files before it locks them: a cleaner running in another test
  // at that moment must not take them away.
  fs::path dir = fs::temp_directory_path() / ("asymov_shm_young_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  touch(dir / "fastrtps_0123456789abcdef");
  touch(dir / "fastrtps_0123456789abcdef_el");
  touch(dir / "fastrtps_port7411");
  ShmCleanReport report = cleanStaleSharedMemory(dir.string(), std::chrono::seconds(60));
  EXPECT_EQ(report.zombie_segments + report.zombie_ports, 0u);
  EXPECT_EQ(report.in_use, 2u);
  EXPECT_TRUE(fs::exists(dir / "fastrtps_0123456789abcdef_el"));
  EXPECT_TRUE(fs::exists(dir / "fastrtps_port7411"));
  fs::remove_all(dir);
}

TEST(ShmCleanup, MissingDirectoryIsHarmless) {
  ShmCleanReport report = cleanStaleSharedMemory("/nonexistent/asymov/shm");
  EXPECT_EQ(report.zombie_segments + report.zombie_ports + report.in_use, 0u);
}

}  // namespace
}  // namespace asymov::transport
