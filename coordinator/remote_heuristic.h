// RemoteHeuristic: the hybrid search's FF values computed by a task worker (asymov-task-worker) over
// DDS — the symbolic half of the search in its own process. The coordinator loads the request's PDDL
// on the worker, checks that it grounds to the same task (facts, actions, initial state), then sends
// one evaluate per expansion (its successors in one batch) with the dynamic heuristic's costs. When the
// worker fails (dead, hung past its deadline, or an error) the service falls back to the in-process heuristic
// for the rest of the search — once, logged and counted; the numbers are the same, so the plan is too.
#pragma once

#include <memory>
#include <string>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/hybrid/heuristic_service.h"
#include "asymov/symbolic_rpc/task_client.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/presence.h"

namespace asymov::coordinator {

struct RemoteHeuristicSpec {
  std::string worker_id;  // empty: any live task worker
  std::string problem_id;
  std::string domain_name, domain_text, problem_name, problem_text;
  double call_timeout_seconds = 5;  // one evaluate; past it the worker counts as hung
};

class RemoteHeuristic final : public hybrid::HeuristicService {
 public:
  // UNAVAILABLE when no task worker answers before `deadline`; FAILED_PRECONDITION when the worker
  // grounds the PDDL differently.
  // `presence` lists the task workers (the coordinator's, made at start-up: a presence reader
  // created per request had to be matched anew, which under DDS Security took longer than the wait).
  static StatusOr<std::unique_ptr<RemoteHeuristic>> create(
      std::shared_ptr<transport::Participant> participant, const transport::PresenceMonitor& presence,
      const symbolic::GroundTask& local, const RemoteHeuristicSpec& spec, const Deadline& deadline);
  ~RemoteHeuristic() override;

  double evaluate(const symbolic::State& s, std::span<const double> costs,
                  std::span<const symbolic::FactId> facts, std::vector<double>& fact_costs,
                  std::vector<symbolic::ActionId>* helpful = nullptr) override;
  // The whole batch in one evaluate round trip.
  void evaluateBatch(std::span<const symbolic::State> states, std::span<const double> costs,
                     std::span<const symbolic::FactId> facts, std::vector<double>& h,
                     std::vector<std::vector<double>>& fact_costs) override;
  std::string describe() const override;

  const std::string& workerId() const { return worker_id_; }
  std::uint64_t remoteEvaluations() const { return remote_evaluations_; }
  std::uint64_t remoteCalls() const { return remote_calls_; }
  bool fellBack() const { return fell_back_; }

 private:
  RemoteHeuristic(std::unique_ptr<symbolic_rpc::TaskServiceClient> client, const symbolic::GroundTask& local,
                  RemoteHeuristicSpec spec, std::string worker_id);
  std::unique_ptr<symbolic_rpc::TaskServiceClient> client_;
  std::unique_ptr<hybrid::HeuristicService> local_;
  RemoteHeuristicSpec spec_;
  std::string worker_id_;
  std::string fallback_reason_;
  std::uint64_t remote_evaluations_ = 0;
  std::uint64_t remote_calls_ = 0;  // evaluate round trips (a batch is one)
  bool fell_back_ = false;
};

}  // namespace asymov::coordinator
