// cleanStaleSharedMemory: removes /dev/shm/fastrtps_* files whose lock nobody holds (fastdds shm clean),
// and the port files and port mutexes that no lock file guards any more.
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

namespace fs = std::filesystem;

// True when some process holds a lock on `path` (a live Fast DDS segment or port).
bool isLocked(const fs::path& path) {
  int fd = ::open(path.c_str(), O_RDWR | O_APPEND | O_CLOEXEC);
  if (fd < 0) return true;  // cannot tell: leave it alone
  bool locked = ::flock(fd, LOCK_EX | LOCK_NB) != 0;
  if (!locked) ::flock(fd, LOCK_UN);
  ::close(fd);
  return locked;
}

// True when `path` was modified within `min_age` (it may belong to a process that is starting: Fast
// DDS creates a file before it locks it). Missing files are not young.
bool isYoung(const fs::path& path, std::chrono::seconds min_age) {
  std::error_code ec;
  auto written = fs::last_write_time(path, ec);
  if (ec) return false;
  return fs::file_time_type::clock::now() - written < min_age;
}

void removeQuietly(const fs::path& path) {
  std::error_code ec;
  fs::remove(path, ec);
}

}  // namespace

ShmCleanReport cleanStaleSharedMemory(const std::string& dir, std::chrono::seconds min_age) {
  ShmCleanReport report;
  static const std::regex kSegmentLock("^fastrtps_[0-9a-z]{16}_el$");
  static const std::regex kPort("^fastrtps_port[0-9]{1,5}(_el|_sl)?$");
  static const std::regex kPortMutex("^sem\\.(fastrtps_port[0-9]{1,5})_mutex$");
  std::error_code ec;
  std::vector<fs::path> segment_locks;
  std::set<std::string> ports;  // port base names (fastrtps_portN), from the port file or a lock file
  std::set<std::string> mutexes;  // port base names that have a sem.*_mutex file
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    std::string name = entry.path().filename().string();
    std::smatch m;
    if (std::regex_match(name, kSegmentLock)) segment_locks.push_back(entry.path());
    if (std::regex_match(name, kPort)) ports.insert(name.substr(0, name.find('_', 9)));
    if (std::regex_match(name, m, kPortMutex)) mutexes.insert(m[1].str());
  }
  for (const auto& lock : segment_locks) {
    const fs::path base = lock.string().substr(0, lock.string().size() - 3);
    if (isLocked(lock) || isYoung(lock, min_age) || isYoung(base, min_age)) {
      ++report.in_use;
      continue;
    }
    removeQuietly(lock);
    removeQuietly(base);
    ++report.zombie_segments;
  }
  // A port is a zombie when neither its exclusive ("_el") nor its shared ("_sl") lock is held: the
  // listener that owned it is gone. More thorough than `fastdds shm clean`, which skips ports that
  // have only a "_sl" lock or none (a suite of DDS tests leaves hundreds of those behind).
  const fs::path root(dir);
  for (const auto& name : ports) {
    const fs::path port = root / name;
    bool held = false;
    for (const char* suffix : {"_el", "_sl"}) {
      const fs::path lock(port.string() + suffix);
      if (fs::exists(lock, ec) && (isLocked(lock) || isYoung(lock, min_age))) held = true;
    }
    if (held || isYoung(port, min_age)) {
      ++report.in_use;
      continue;
    }
    removeQuietly(port.string() + "_el");
    removeQuietly(port.string() + "_sl");
    removeQuietly(port);
    removeQuietly(root / ("sem." + name + "_mutex"));
    ++report.zombie_ports;
  }
  // A port mutex whose port is gone guards nothing.
  for (const auto& name : mutexes) {
    if (ports.count(name)) continue;
    const fs::path mutex = root / ("sem." + name + "_mutex");
    if (isYoung(mutex, min_age)) continue;
    removeQuietly(mutex);
    ++report.orphan_mutexes;
  }
  return report;
}

}  // namespace asymov::transport
