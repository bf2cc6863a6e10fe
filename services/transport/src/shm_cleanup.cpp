// cleanStaleSharedMemory: removes /dev/shm/fastrtps_* files whose lock nobody holds (fastdds shm clean).
#include "asymov/transport/shm_cleanup.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <set>
#include <vector>

namespace asymov::transport {
namespace {

// True when some process holds a lock on `path` (a live Fast DDS segment or port).
bool isLocked(const std::filesystem::path& path) {
  int fd = ::open(path.c_str(), O_RDWR | O_APPEND | O_CLOEXEC);
  if (fd < 0) return true;  // cannot tell: leave it alone
  bool locked = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
  if (!locked) ::flock(fd, LOCK_UN);
  ::close(fd);
  return locked;
}

void removeQuietly(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
}

}  // namespace

ShmCleanReport cleanStaleSharedMemory(const std::string& dir) {
  ShmCleanReport report;
  static const std::regex kSegmentLock("^fastrtps_[0-9a-z]{16}_el$");
  static const std::regex kPortLock("^fastrtps_port[0-9]{1,5}_el$");
  std::error_code ec;
  std::vector<std::filesystem::path> segment_locks;
  std::set<std::string> ports;  // port base paths that have an exclusive "_el" lock file
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    std::string name = entry.path().filename().string();
    if (std::regex_match(name, kSegmentLock)) segment_locks.push_back(entry.path());
    if (std::regex_match(name, kPortLock))
      ports.insert(entry.path().string().substr(0, entry.path().string().size() - 3));
  }
  for (const auto& lock : segment_locks) {
    if (isLocked(lock)) {
      ++report.in_use;
      continue;
    }
    std::string base = lock.string().substr(0, lock.string().size() - 3);
    removeQuietly(lock);
    removeQuietly(base);
    ++report.zombie_segments;
  }
  // As `fastdds shm clean`, only ports with an "_el" lock are candidates; more conservative than it,
  // a port is a zombie only when neither "_el" nor a "_sl" (shared) lock is held.
  for (const auto& base : ports) {
    bool held = false;
    for (const char* suffix : {"_el", "_sl"}) {
      std::filesystem::path lock(base + suffix);
      if (std::filesystem::exists(lock, ec) && isLocked(lock)) held = true;
    }
    if (held) {
      ++report.in_use;
      continue;
    }
    std::filesystem::path port_file(base);
    removeQuietly(base + "_el");
    removeQuietly(base + "_sl");
    removeQuietly(port_file);
    removeQuietly(port_file.parent_path() / ("sem." + port_file.filename().string() + "_mutex"));
    ++report.zombie_ports;
  }
  return report;
}

}  // namespace asymov::transport
