// TaskServiceClient: the caller's side of the task worker (asymov-task-worker) over DDS — load a
// PDDL problem under an id, evaluate batches of states with h_FF/h_add/h_max, and the symbolic
// queries (applicable, successor, goal). Every call takes a deadline and returns a future that
// always resolves (UNAVAILABLE when the worker is lost, DEADLINE_EXCEEDED, CANCELLED, or the
// worker's status such as INVALID_ARGUMENT with the PDDL diagnostics). The returned futures are
// deferred: the reply is decoded on get() (wait_for() reports std::future_status::deferred).
// Calls made close together travel in one DDS sample (RpcClient batching); flush() sends now.
#pragma once

#include <cstdint>
#include <future>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/symbolic/heuristic.h"
#include "asymov/symbolic/state.h"
#include "asymov/symbolic_rpc/task_codec.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/rpc_client.h"

namespace asymov::symbolic_rpc {

// What the worker reports about a loaded problem.
struct ProblemInfo {
  std::string problem_id;
  std::uint32_t num_facts = 0;
  std::uint32_t num_actions = 0;
  std::uint32_t num_static_facts = 0;
  std::uint32_t words_per_state = 0;
  bool uses_action_costs = false;
  symbolic::State initial_state;
};

class TaskServiceClient {
 public:
  // A client of worker `worker_id` (options.server_id is overwritten with it).
  static StatusOr<std::unique_ptr<TaskServiceClient>> create(
      std::shared_ptr<transport::Participant> participant, const std::string& worker_id,
      transport::RpcClientOptions options = {});
  TaskServiceClient(const TaskServiceClient&) = delete;
  TaskServiceClient& operator=(const TaskServiceClient&) = delete;

  Status waitForWorker(const Deadline& deadline);
  bool workerAvailable() const;

  // Loads (or replaces) problem `problem_id` from PDDL text; the names are used in diagnostics.
  std::future<StatusOr<ProblemInfo>> load(const std::string& problem_id, const std::string& domain_name,
                                          const std::string& domain_text, const std::string& problem_name,
                                          const std::string& problem_text, Deadline deadline);
  // Reads both files and loads them (file errors resolve at once to NOT_FOUND).
  std::future<StatusOr<ProblemInfo>> loadFiles(const std::string& problem_id, const std::string& domain_path,
                                               const std::string& problem_path, Deadline deadline);
  // One result per state, in order. `cost_override` is empty or one cost per action.
  std::future<StatusOr<std::vector<symbolic::HeuristicResult>>> evaluate(
      const std::string& problem_id, HeuristicKind kind, std::span<const symbolic::State> states,
      std::span<const double> cost_override, Deadline deadline);
  // The same, plus the relaxed cost of each fact of `fact_costs_of` in each state (+inf: unreachable).
  struct Evaluation {
    symbolic::HeuristicResult result;
    std::vector<double> fact_costs;
  };
  std::future<StatusOr<std::vector<Evaluation>>> evaluateWithFactCosts(
      const std::string& problem_id, HeuristicKind kind, std::span<const symbolic::State> states,
      std::span<const double> cost_override, std::span<const symbolic::FactId> fact_costs_of,
      Deadline deadline);
  std::future<StatusOr<std::vector<symbolic::ActionId>>> applicable(const std::string& problem_id,
                                                                    const symbolic::State& state,
                                                                    Deadline deadline);
  // FAILED_PRECONDITION when `action` is not applicable in `state`.
  std::future<StatusOr<symbolic::State>> successor(const std::string& problem_id,
                                                   const symbolic::State& state, symbolic::ActionId action,
                                                   Deadline deadline);
  std::future<StatusOr<bool>> goal(const std::string& problem_id, const symbolic::State& state,
                                   Deadline deadline);
  // NOT_FOUND when the problem is not loaded.
  std::future<Status> unload(const std::string& problem_id, Deadline deadline);

  void flush();
  transport::RpcClient& rpc() { return *rpc_; }

 private:
  explicit TaskServiceClient(std::unique_ptr<transport::RpcClient> rpc);
  std::future<transport::RpcReply> sendEvaluate(const std::string& problem_id, HeuristicKind kind,
                                                std::span<const symbolic::State> states,
                                                std::span<const double> cost_override,
                                                std::span<const symbolic::FactId> fact_costs_of,
                                                Deadline deadline);
  std::unique_ptr<transport::RpcClient> rpc_;
};

}  // namespace asymov::symbolic_rpc
