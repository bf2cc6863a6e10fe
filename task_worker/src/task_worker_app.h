// TaskWorkerApp: the task worker process's core — a registry of loaded ground tasks keyed by
// problem id, served over DDS by an RpcServer (role "task") with the methods of idl/task.idl:
// load, evaluate (batched h_FF/h_add/h_max), applicable, successor, goal, unload. Heuristic
// instances keep per-thread scratch, so each problem keeps a small pool of them per kind.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <vector>

#include "asymov/core/status.h"
#include "asymov/symbolic/heuristic.h"
#include "asymov/symbolic/task.h"
#include "asymov/symbolic_rpc/task_codec.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/rpc_server.h"

namespace asymov::task_worker {

struct TaskWorkerOptions {
  std::string worker_id = "task-worker";
  std::size_t threads = 2;
};

// One loaded problem: the ground task and pooled heuristic evaluators.
class LoadedProblem {
 public:
  explicit LoadedProblem(std::shared_ptr<const symbolic::GroundTask> task) : task_(std::move(task)) {}
  const symbolic::GroundTask& task() const { return *task_; }
  // A heuristic of `kind` for the caller's exclusive use; give it back with release().
  std::unique_ptr<symbolic::RelaxedHeuristic> acquire(symbolic_rpc::HeuristicKind kind);
  void release(symbolic_rpc::HeuristicKind kind, std::unique_ptr<symbolic::RelaxedHeuristic> heuristic);

 private:
  std::shared_ptr<const symbolic::GroundTask> task_;
  std::mutex mutex_;
  std::map<symbolic_rpc::HeuristicKind, std::vector<std::unique_ptr<symbolic::RelaxedHeuristic>>> pool_;
};

class TaskWorkerApp {
 public:
  // Without DDS (handlers called directly).
  explicit TaskWorkerApp(TaskWorkerOptions options) : options_(std::move(options)) {}
  // Creates the RpcServer on `participant` and registers the handlers.
  static StatusOr<std::unique_ptr<TaskWorkerApp>> create(std::shared_ptr<transport::Participant> participant,
                                                         TaskWorkerOptions options);
  TaskWorkerApp(const TaskWorkerApp&) = delete;
  TaskWorkerApp& operator=(const TaskWorkerApp&) = delete;
  ~TaskWorkerApp();

  // Handlers (also callable without DDS): payload in, payload or status out.
  StatusOr<transport::Bytes> handleLoad(const transport::RequestContext& context,
                                        const transport::Bytes& payload);
  StatusOr<transport::Bytes> handleEvaluate(const transport::RequestContext& context,
                                            const transport::Bytes& payload);
  StatusOr<transport::Bytes> handleApplicable(const transport::RequestContext& context,
                                              const transport::Bytes& payload);
  StatusOr<transport::Bytes> handleSuccessor(const transport::RequestContext& context,
                                             const transport::Bytes& payload);
  StatusOr<transport::Bytes> handleGoal(const transport::RequestContext& context,
                                        const transport::Bytes& payload);
  StatusOr<transport::Bytes> handleUnload(const transport::RequestContext& context,
                                          const transport::Bytes& payload);

  std::size_t problemCount() const;
  const std::string& workerId() const { return options_.worker_id; }

 private:
  StatusOr<std::shared_ptr<LoadedProblem>> find(const std::string& problem_id) const;

  TaskWorkerOptions options_;
  mutable std::shared_mutex mutex_;
  std::map<std::string, std::shared_ptr<LoadedProblem>> problems_;
  std::unique_ptr<transport::RpcServer>
      server_;  // last: destroyed first, so no handler outlives the registry
};

}  // namespace asymov::task_worker
