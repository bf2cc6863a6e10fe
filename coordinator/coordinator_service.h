// CoordinatorService: the plan service of asymov-coordinator (idl/plan_service.idl, RpcServer role
// "coordinator", method "plan"). Each request's files are written to a private temporary folder and
// planned with exactly the pipeline of `asymov plan` (hybrid::runPlanningPipeline), its roadmaps
// grown by the roadmap workers (WorkerPool + DistributedRoadmapBackend) unless embedded_roadmaps.
// One request plans at a time; the others wait in the server's queue. shutdown() cancels the
// running request and answers every other one UNAVAILABLE (exit code 40).
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/hybrid/hybrid_search.h"
#include "asymov/idl/plan_service.h"
#include "asymov/idl/plan_servicePubSubTypes.h"
#include "asymov/roadmap_rpc/worker_pool.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/presence.h"
#include "asymov/transport/publisher.h"
#include "asymov/transport/rpc_server.h"

namespace asymov::coordinator {

inline constexpr const char* kCoordinatorRole = "coordinator";
inline constexpr const char* kPlanMethod = "plan";
inline constexpr const char* kPlanProgressTopic = "asymov/plan_progress";

struct CoordinatorOptions {
  std::string id = "coordinator";
  // Roadmap workers the first requests wait for, up to worker_wait, until the team has formed once;
  // later requests (and those that waited in vain) go on with the workers there are, or with
  // roadmaps grown in process when there is none, and say so in their statistics ("team").
  std::size_t min_workers = 1;
  std::chrono::milliseconds worker_wait{10000};
  std::chrono::milliseconds worker_timeout{20000};  // one grow on one worker; past it: hung
  bool embedded_roadmaps = false;                   // grow roadmaps in this process (no workers)
  std::string work_dir;                             // temporary folders go here (default: system temp)
  // FF values from a task worker (asymov-task-worker) instead of this process: "" = in process,
  // "any" = any live task worker, else that worker's id. Without one within worker_wait the
  // request goes on in process (logged, and said in the plan statistics).
  std::string task_worker;
  int threads = 1;  // threads of the in-process heuristic (the plan is the same for any number)
};

class CoordinatorService {
 public:
  static StatusOr<std::unique_ptr<CoordinatorService>> create(
      std::shared_ptr<transport::Participant> participant, CoordinatorOptions options);
  ~CoordinatorService();
  CoordinatorService(const CoordinatorService&) = delete;
  CoordinatorService& operator=(const CoordinatorService&) = delete;

  // Plans one request (what the "plan" method runs); one at a time whatever its source (DDS, ROS 2).
  // `cancel` aborts it; `progress` (optional) sees the search's progress too.
  plan_service::PlanResult plan(const plan_service::PlanRequest& request, const CancelToken& cancel,
                                const hybrid::ProgressFn& progress = {});
  // Called after every request with the request and its result (e.g. the ROS 2 bridge publishes the
  // scene and the plan). Runs on the planning thread.
  using Observer = std::function<void(const plan_service::PlanRequest&, const plan_service::PlanResult&)>;
  void setObserver(Observer observer);
  // Cancels the running request (its result: UNAVAILABLE, exit 40) and refuses the queued ones.
  void shutdown();
  std::shared_ptr<roadmap_rpc::WorkerPool> pool() const { return pool_; }

 private:
  CoordinatorService() = default;
  StatusOr<transport::Bytes> handlePlan(const transport::RequestContext& context,
                                        const transport::Bytes& payload);
  plan_service::PlanResult planOne(const plan_service::PlanRequest& request, const CancelToken& cancel,
                                   const hybrid::ProgressFn& progress);

  CoordinatorOptions options_;
  std::shared_ptr<transport::Participant> participant_;
  std::shared_ptr<roadmap_rpc::WorkerPool> pool_;
  std::shared_ptr<transport::PresenceMonitor> task_presence_;  // task workers (with --task-worker)
  std::unique_ptr<transport::Publisher<plan_service::PlanProgressPubSubType>> progress_;
  std::unique_ptr<transport::RpcServer> server_;
  std::atomic<bool> shutting_down_{false};
  std::atomic<bool> team_formed_{false};  // min_workers were usable once
  std::mutex plan_mutex_;                 // one plan at a time
  std::mutex observer_mutex_;
  Observer observer_;
  std::mutex running_mutex_;
  CancelToken running_;  // of the request being planned
  std::atomic<std::uint64_t> request_counter_{0};
};

// Checks a client-given file name: a plain name (no folder, not "." or ".."); INVALID_ARGUMENT if not.
Status checkInputFileName(const std::string& name, const char* what);

}  // namespace asymov::coordinator
