// Unit tests of ShmParticipantId on a scratch directory: ids whose Fast DDS port lock files exist
// (a live or a killed process) are skipped, reservations of this process do not collide, a released
// id is given again.
#include "asymov/transport/shm_participant_id.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace asymov::transport {
namespace {

namespace fs = std::filesystem;

void touch(const fs::path& p) { std::ofstream(p) << "x"; }

std::string lockOf(int domain, int id, int offset = 0) {
  return "fastrtps_port" + std::to_string(ShmParticipantId::metatrafficPort(domain, id) + offset) + "_el";
}

TEST(ShmParticipantId, SkipsIdsWhosePortLocksExistAndReservationsDoNotCollide) {
  const fs::path dir = fs::temp_directory_path() / ("asymov_shm_id_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_EQ(ShmParticipantId::metatrafficPort(0, 0), 7410);
  EXPECT_EQ(ShmParticipantId::metatrafficPort(3, 2), 7400 + 750 + 14);
  {
    auto first = ShmParticipantId::reserve(5, dir.string());
    ASSERT_TRUE(first.has_value());
    EXPECT_EQ(first->id(), 0);
  }                              // released
  touch(dir / lockOf(5, 0));     // id 0: a killed (or live) process's metatraffic port
  touch(dir / lockOf(5, 1, 1));  // id 1: its user-data port
  auto a = ShmParticipantId::reserve(5, dir.string());
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->id(), 2);
  auto b = ShmParticipantId::reserve(5, dir.string());  // a holds 2
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->id(), 3);
  auto other_domain = ShmParticipantId::reserve(6, dir.string());
  ASSERT_TRUE(other_domain.has_value());
  EXPECT_EQ(other_domain->id(), 0);
  ShmParticipantId moved = std::move(*a);
  a.reset();
  EXPECT_EQ(moved.id(), 2);
  auto c = ShmParticipantId::reserve(5, dir.string());  // 2 still held through the moved object
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->id(), 4);
  { ShmParticipantId drop = std::move(moved); }
  auto d = ShmParticipantId::reserve(5, dir.string());
  ASSERT_TRUE(d.has_value());
  EXPECT_EQ(d->id(), 2);
  fs::remove_all(dir);
}

TEST(ShmParticipantId, EveryIdTakenOrNoDirectoryLetsFastDdsChoose) {
  EXPECT_FALSE(ShmParticipantId::reserve(0, "/nonexistent/asymov/shm").has_value());
  const fs::path dir = fs::temp_directory_path() / ("asymov_shm_id_full_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (int id = 0; id <= ShmParticipantId::kMaxId; ++id) touch(dir / lockOf(7, id));
  EXPECT_FALSE(ShmParticipantId::reserve(7, dir.string()).has_value());
  fs::remove_all(dir);
}

}  // namespace
}  // namespace asymov::transport
