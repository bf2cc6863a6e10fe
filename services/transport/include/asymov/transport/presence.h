// Worker presence (presence.idl, topic "asymov/presence"): a PresenceAnnouncer publishes one worker's
// {id, role, capacity, protocol version}; a PresenceMonitor lists the live workers, drops a worker
// when its liveliness (lease 1 s) or participant (lease 2 s) is lost or it withdraws, and refuses
// workers speaking another protocol version with a clear log line.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/transport/participant.h"

namespace asymov::transport {

inline constexpr const char* kPresenceTopic = "asymov/presence";

struct WorkerInfo {
  std::string worker_id;
  std::string role;
  std::uint32_t capacity = 0;
  std::uint32_t protocol_version = 0;
  std::string host;
  std::int64_t pid = 0;
};

class PresenceAnnouncer {
 public:
  // Publishes `info` (protocol_version 0 = protocolVersion()); withdrawn on destruction.
  static StatusOr<std::unique_ptr<PresenceAnnouncer>> create(std::shared_ptr<Participant> participant,
                                                             WorkerInfo info);
  ~PresenceAnnouncer();
  PresenceAnnouncer(const PresenceAnnouncer&) = delete;
  PresenceAnnouncer& operator=(const PresenceAnnouncer&) = delete;
  const WorkerInfo& info() const;

  struct Impl;

 private:
  explicit PresenceAnnouncer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

enum class PresenceEvent { kJoined, kLost, kRefused };

class PresenceMonitor {
 public:
  using Callback = std::function<void(PresenceEvent, const WorkerInfo&)>;
  // `on_change` (optional) runs on the DDS listener thread; keep it short.
  static StatusOr<std::unique_ptr<PresenceMonitor>> create(std::shared_ptr<Participant> participant,
                                                           Callback on_change = {});
  ~PresenceMonitor();
  PresenceMonitor(const PresenceMonitor&) = delete;
  PresenceMonitor& operator=(const PresenceMonitor&) = delete;

  std::vector<WorkerInfo> liveWorkers() const;
  std::optional<WorkerInfo> worker(const std::string& worker_id) const;
  // Workers seen with another protocol version (never listed as live).
  std::vector<WorkerInfo> refusedWorkers() const;
  // Waits until `worker_id` is live (true) or the deadline passes (false).
  bool waitForWorker(const std::string& worker_id, const Deadline& deadline) const;
  // Waits until `worker_id` is no longer live.
  bool waitForLoss(const std::string& worker_id, const Deadline& deadline) const;
  bool waitForRefused(const std::string& worker_id, const Deadline& deadline) const;

  struct Impl;

 private:
  explicit PresenceMonitor(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace asymov::transport
