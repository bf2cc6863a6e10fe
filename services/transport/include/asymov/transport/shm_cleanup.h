// Removal of shared-memory files left in /dev/shm by Fast DDS processes that died (SIGKILL, crash):
// the same rule as `fastdds shm clean` — a segment or port whose lock file nobody holds is a zombie.
#pragma once

#include <cstddef>
#include <string>

namespace asymov::transport {

struct ShmCleanReport {
  std::size_t zombie_segments = 0;  // removed
  std::size_t zombie_ports = 0;     // removed
  std::size_t in_use = 0;           // segments and ports still held by live processes
};

// Scans `dir` (default /dev/shm) for fastrtps_* files and removes the zombies. Never touches files
// of live processes.
ShmCleanReport cleanStaleSharedMemory(const std::string& dir = "/dev/shm");

}  // namespace asymov::transport
