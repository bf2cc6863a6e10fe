// Removal of shared-memory files left in /dev/shm by Fast DDS processes that died (SIGKILL, crash):
// as `fastdds shm clean`, a segment or port whose lock file nobody holds is a zombie (here also a port
// with only a shared lock or none, and a port mutex without its port).
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace asymov::transport {

struct ShmCleanReport {
  std::size_t zombie_segments = 0;  // removed
  std::size_t zombie_ports = 0;     // removed
  std::size_t orphan_mutexes = 0;   // sem.fastrtps_portN_mutex files without their port, removed
  std::size_t in_use = 0;           // segments and ports held by live processes (or too new to tell)
};

// Scans `dir` (default /dev/shm) for fastrtps_* files and removes the zombies. Never touches files
// of live processes, nor files younger than `min_age` (a process that is starting creates its files
// before it locks them: tests clean up while other tests start their participants).
ShmCleanReport cleanStaleSharedMemory(const std::string& dir = "/dev/shm",
                                      std::chrono::seconds min_age = std::chrono::seconds(2));

}  // namespace asymov::transport
