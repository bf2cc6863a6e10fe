// DistributedRoadmapBackend: the WorldModel's roadmaps grown by the roadmap workers (WorkerPool).
// A roadmap is created or extended on a worker with exactly the settings and seed the embedded mode
// would use; the worker replays the nodes the search added locally (addNode) before extending and
// answers with the whole roadmap (persistence format), which replaces the coordinator's local copy —
// so the search sees the very roadmap local growth would have given, and plans are the same in both
// modes. Initial roadmaps of every robot and composed robot are prefetched in the background, in
// parallel across the workers. When no worker can serve (every attempt failed), the roadmap grows
// locally from the same state (still the same roadmap) and the fallback is counted and logged.
// Also spreads the final validation of the plan's trajectories (validate_path) over the workers.
#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

#include "asymov/core/deadline.h"
#include "asymov/plan/plan_file.h"
#include "asymov/roadmap/roadmap_backend.h"
#include "asymov/roadmap_rpc/worker_pool.h"

namespace asymov::roadmap_rpc {

class DistributedRoadmapBackend : public roadmap::RoadmapBackend {
 public:
  // `pool` must have its scene set (WorkerPool::setScene) to the scene of the WorldModel; `cancel`
  // aborts waiting (the plan request was cancelled).
  DistributedRoadmapBackend(std::shared_ptr<WorkerPool> pool, CancelToken cancel = {},
                            std::chrono::milliseconds request_timeout = std::chrono::seconds(120));

  void prefetch(const std::vector<roadmap::RoadmapSpec>& specs, int n_nodes) override;
  std::unique_ptr<roadmap::Roadmap> create(const roadmap::RoadmapSpec& spec, int n_nodes,
                                           const Deadline& deadline) override;
  int extend(const roadmap::RoadmapSpec& spec, std::unique_ptr<roadmap::Roadmap>& map, int n_nodes,
             const Deadline& deadline) override;

  // Every motion of the plan checked by a worker's validate_path (static environment), in parallel.
  // Adds "remote_validation" figures to `statistics`; DATA_LOSS-free: INTERNAL when a worker finds
  // a trajectory invalid. Motions no worker could check are counted, not failed.
  Status validatePlan(const plan::PlanFile& plan, nlohmann::json& statistics);
  // Figures of this backend (one plan request): grow requests, re-sent requests, sources (grown /
  // memory / file / snapshot), local fallbacks, roadmaps by worker; and the pool's since its start
  // ("pool_since_start": dropped workers and why).
  nlohmann::json statistics() const;

 private:
  struct BodyState {
    std::uint64_t hash = 0;          // history hash of the state the workers know
    std::size_t snapshot_nodes = 0;  // nodes of that state (later ones were added locally)
    transport::Bytes snapshot;       // that state, for a worker that does not have it
    bool local = false;              // grown locally from now on (no worker could serve)
    std::shared_ptr<WorkerPool::Ticket> prefetch;
  };
  PoolRequest growRequest(const roadmap::RoadmapSpec& spec, const BodyState& state,
                          const roadmap::Roadmap* map, int n_nodes, Priority priority,
                          const Deadline& deadline) const;
  // Decodes a grow reply into a roadmap and records its state; error statuses when it cannot.
  StatusOr<std::unique_ptr<roadmap::Roadmap>> accept(const roadmap::RoadmapSpec& spec, BodyState& state,
                                                     const PoolResponse& response,
                                                     std::uint32_t* nodes_added);
  Deadline limit(const Deadline& deadline) const;

  std::shared_ptr<WorkerPool> pool_;
  CancelToken cancel_;
  std::chrono::milliseconds request_timeout_;
  mutable std::mutex mutex_;
  std::map<std::string, BodyState> bodies_;
  std::map<std::string, std::uint64_t> sources_;  // "grown", "memory", "file", "snapshot"
  std::map<std::string, std::uint64_t> per_worker_;
  std::uint64_t grow_requests_ = 0, local_fallbacks_ = 0, prefetched_ = 0;
  std::uint64_t resent_ = 0;  // attempts beyond the first, over this request's pool requests
  double wait_seconds_ = 0;   // time the search waited for workers
};

}  // namespace asymov::roadmap_rpc
