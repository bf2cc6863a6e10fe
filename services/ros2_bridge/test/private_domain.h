// privateDomainId(): a DDS domain id no other ROS 2 bridge test process uses at the same time
// (ctest -j runs the test cases as parallel processes, and they share topic names). Held through
// an flock on /tmp/asymov-ros2-domain-<id>.lock until the process exits.
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdint>
#include <string>

namespace asymov::ros2::testing {

inline constexpr std::uint32_t kFirstTestDomain = 150;
inline constexpr std::uint32_t kLastTestDomain = 232;  // highest id Fast DDS maps to UDP ports

inline std::uint32_t privateDomainId() {
  static const std::uint32_t domain = [] {
    const std::uint32_t span = kLastTestDomain - kFirstTestDomain + 1;
    const auto start = static_cast<std::uint32_t>(::getpid()) % span;
    for (std::uint32_t i = 0; i < span; ++i) {
      const std::uint32_t id = kFirstTestDomain + (start + i) % span;
      const std::string path = "/tmp/asymov-ros2-domain-" + std::to_string(id) + ".lock";
      int fd = ::open(path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0666);
      if (fd < 0) continue;
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return id;  // fd stays open: the lock lives with us
      ::close(fd);
    }
    return kFirstTestDomain + start;  // all taken: fall back to the pid's choice
  }();
  return domain;
}

}  // namespace asymov::ros2::testing
