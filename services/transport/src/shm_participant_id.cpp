// ShmParticipantId: participant ids that skip the ports a killed Fast DDS process left behind.
#include "asymov/transport/shm_participant_id.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <system_error>
#include <utility>

namespace asymov::transport {

namespace {

bool exists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec);
}

// Fast DDS's lock file of a port: present while a process listens on it, and after it was killed.
bool portTaken(const std::string& dir, int port) {
  const std::string base = dir + "/fastrtps_port" + std::to_string(port);
  return exists(base + "_el") || exists(base + "_sl");
}

}  // namespace

std::optional<ShmParticipantId> ShmParticipantId::reserve(int domain, const std::string& dir) {
  for (int id = 0; id <= kMaxId; ++id) {
    const int port = metatrafficPort(domain, id);
    if (portTaken(dir, port) || portTaken(dir, port + 1)) continue;
    const std::string lock =
        dir + "/asymov_participant_" + std::to_string(domain) + "_" + std::to_string(id) + ".lock";
    // Read-only: a lock file another user's process created (mode 0644 under its umask) still locks.
    const int fd = ::open(lock.c_str(), O_RDONLY | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0) continue;  // not here and the directory not writable (none usable: Fast DDS chooses)
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {  // another asymov participant is being created with it
      ::close(fd);
      continue;
    }
    // Its ports may have been taken between the check and the lock.
    if (portTaken(dir, port) || portTaken(dir, port + 1)) {
      ::close(fd);
      continue;
    }
    return ShmParticipantId(id, fd);
  }
  return std::nullopt;
}

ShmParticipantId::ShmParticipantId(ShmParticipantId&& other) noexcept
    : id_(std::exchange(other.id_, -1)), fd_(std::exchange(other.fd_, -1)) {}

ShmParticipantId& ShmParticipantId::operator=(ShmParticipantId&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    id_ = std::exchange(other.id_, -1);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

ShmParticipantId::~ShmParticipantId() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace asymov::transport
