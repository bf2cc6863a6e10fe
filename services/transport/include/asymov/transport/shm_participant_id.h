// Participant ids that do not reuse a dead process's shared-memory ports.
//
// A Fast DDS participant listens on shared-memory ports numbered like its UDP unicast ports (7400 +
// 250 domain + 10 + 2 id, and + 1). Fast DDS 2.9 picks the lowest id no live process holds, so a
// process started after a SIGKILL takes the killed one's id: it resets the dead port (a new segment
// under the same name), while every peer that wrote to the dead process keeps the old segment open
// in its cache of opened ports and goes on writing there. The new process is then never heard from
// by those peers (seen in the soak: five consecutive clients, each "no asymov coordinator answered",
// after a roadmap worker was killed). A killed process leaves its port lock files ("_el") behind,
// unlocked; an exited one removes them. So an id whose port lock file exists, locked or not, is not
// taken: the killed one's files stay as its tombstone until `fastdds shm clean` removes them.
#pragma once

#include <optional>
#include <string>

namespace asymov::transport {

// An id held for one participant of this host and domain: reserved against other asymov
// participants (a lock file in `dir`, held while this object lives) and chosen among the ids whose
// Fast DDS port lock files are absent. Movable, not copyable.
class ShmParticipantId {
 public:
  static constexpr int kMaxId = 119;  // 2 id + 11 < 250: the ports stay within the domain's range

  // The lowest free id, or nullopt when none is (then let Fast DDS choose).
  static std::optional<ShmParticipantId> reserve(int domain, const std::string& dir = "/dev/shm");
  // Fast DDS's shared-memory (and UDP) metatraffic unicast port of `id` on `domain`.
  static int metatrafficPort(int domain, int id) { return 7400 + 250 * domain + 10 + 2 * id; }

  ShmParticipantId(ShmParticipantId&& other) noexcept;
  ShmParticipantId& operator=(ShmParticipantId&& other) noexcept;
  ShmParticipantId(const ShmParticipantId&) = delete;
  ShmParticipantId& operator=(const ShmParticipantId&) = delete;
  ~ShmParticipantId();

  int id() const { return id_; }

 private:
  ShmParticipantId(int id, int fd) : id_(id), fd_(fd) {}
  int id_ = -1;
  int fd_ = -1;  // the reservation lock (flock), closed when released
};

}  // namespace asymov::transport
