// WorkerPool: the coordinator's view of the roadmap workers (asymov-roadmap-worker). It discovers
// them through worker presence (role "roadmap"), keeps one RpcClient per worker, and runs requests
// on them: at most `capacity` at a time per worker, urgent requests (the search waits for them)
// before background ones (prefetch), a body's requests on the worker that holds its roadmap when
// that worker is free and on the least loaded free worker otherwise — so the search never waits for
// one busy or slow worker while another could serve. A worker that is lost (liveliness, UNAVAILABLE)
// or hangs (a request's deadline expires) is dropped and its requests are re-sent to another worker,
// at most max_attempts times per request; every re-send is logged (spdlog) and counted. A worker
// that joins late takes work at once; a dropped worker that comes back (presence again) is re-admitted.
#pragma once

#include <asymov/idl/common.h>

#include <chrono>
#include <cstdint>
#include <future>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/rpc_types.h"

namespace asymov::roadmap_rpc {

struct WorkerPoolOptions {
  // One attempt of one request on one worker: past it the worker counts as hung and is dropped.
  std::chrono::milliseconds attempt_timeout{20000};
  int max_attempts = 4;  // per request, over all workers
  // Queued requests fail (UNAVAILABLE) when no worker at all is live for this long.
  std::chrono::milliseconds no_worker_timeout{10000};
  std::uint32_t max_slots_per_worker = 0;  // 0 = the worker's announced capacity
};

enum class Priority { kUrgent, kBackground };

struct PoolRequest {
  std::string method;
  transport::Bytes payload;
  // Sent instead of `payload` to a worker that is not the affinity's holder, or after NOT_FOUND
  // (e.g. the request with the base roadmap attached). Empty: always `payload`.
  transport::Bytes payload_elsewhere;
  std::string affinity;  // body name whose roadmap the serving worker then holds; empty: any worker
  Priority priority = Priority::kUrgent;
  Deadline deadline;        // of the whole request, over all attempts
  bool needs_scene = true;  // the worker must have loaded the pool's scene first
};

struct PoolResponse {
  StatusOr<transport::Bytes> payload = unavailable("not run");
  std::string worker;  // who answered (last tried)
  int attempts = 0;
};

class WorkerPool {
 public:
  static StatusOr<std::shared_ptr<WorkerPool>> create(std::shared_ptr<transport::Participant> participant,
                                                      WorkerPoolOptions options = {});
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Waits until at least n workers are usable; UNAVAILABLE naming how many were seen otherwise.
  Status waitForWorkers(std::size_t n, const Deadline& deadline);
  std::vector<std::string> usableWorkers() const;
  // Usable workers plus dropped ones that may be re-admitted soon (being probed, or seen live again).
  std::size_t recoverableWorkers() const;
  // The scene every worker loads (load_scene) before serving a request that needs it, with the files
  // it reads (meshes, OctoMaps, URDFs; names relative to its folder).
  void setScene(const std::string& file_name, const std::string& yaml_text,
                std::vector<common::SceneFile> files = {});

  class Ticket;
  // Queues a request; the future always resolves (at the latest at request.deadline).
  std::shared_ptr<Ticket> submit(PoolRequest request);
  // Moves a background request still waiting in the queue to the front.
  void promote(const std::shared_ptr<Ticket>& ticket);
  static PoolResponse wait(const std::shared_ptr<Ticket>& ticket);

  // Figures: requests, re-sent requests, snapshot re-sends, dropped workers (and why), per worker.
  nlohmann::json statistics() const;
  std::uint64_t resentCount() const;

  struct Impl;

 private:
  explicit WorkerPool(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace asymov::roadmap_rpc
