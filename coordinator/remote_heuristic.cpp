// RemoteHeuristic: FF values from a task worker, with a one-time fallback to the in-process heuristic.
#include "remote_heuristic.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "asymov/transport/presence.h"

namespace asymov::coordinator {

namespace {

constexpr const char* kTaskRole = "task";

StatusOr<std::string> findTaskWorker(const transport::PresenceMonitor& monitor, const std::string& wanted,
                                     const Deadline& deadline) {
  while (true) {
    auto live = monitor.liveWorkers();
    std::sort(live.begin(), live.end(),
              [](const auto& a, const auto& b) { return a.worker_id < b.worker_id; });
    for (const auto& w : live) {
      if (w.role == kTaskRole && (wanted.empty() || w.worker_id == wanted)) return w.worker_id;
    }
    if (deadline.expired()) {
      return unavailable(wanted.empty()
                             ? std::string("no task worker (asymov-task-worker) on this DDS domain")
                             : "task worker '" + wanted + "' is not on this DDS domain");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace

StatusOr<std::unique_ptr<RemoteHeuristic>> RemoteHeuristic::create(
    std::shared_ptr<transport::Participant> participant, const transport::PresenceMonitor& presence,
    const symbolic::GroundTask& local, const RemoteHeuristicSpec& spec, const Deadline& deadline) {
  auto worker = findTaskWorker(presence, spec.worker_id, deadline);
  if (!worker.isOk()) return worker.status();
  auto client = symbolic_rpc::TaskServiceClient::create(participant, *worker);
  if (!client.isOk()) return client.status();
  if (Status s = (*client)->waitForWorker(deadline); !s.isOk()) return s;
  auto info = (*client)
                  ->load(spec.problem_id, spec.domain_name, spec.domain_text, spec.problem_name,
                         spec.problem_text, deadline)
                  .get();
  if (!info.isOk()) return info.status();
  if (info->num_facts != local.numFacts() || info->num_actions != local.numActions() ||
      !(info->initial_state == local.initialState())) {
    return failedPrecondition("task worker " + *worker + " grounds the problem to " +
                              std::to_string(info->num_facts) + " facts / " +
                              std::to_string(info->num_actions) + " actions, this process to " +
                              std::to_string(local.numFacts()) + " / " + std::to_string(local.numActions()) +
                              " (different asymov versions?)");
  }
  return std::unique_ptr<RemoteHeuristic>(new RemoteHeuristic(std::move(*client), local, spec, *worker));
}

RemoteHeuristic::RemoteHeuristic(std::unique_ptr<symbolic_rpc::TaskServiceClient> client,
                                 const symbolic::GroundTask& local, RemoteHeuristicSpec spec,
                                 std::string worker_id)
    : client_(std::move(client)),
      local_(hybrid::makeLocalHeuristic(local)),
      spec_(std::move(spec)),
      worker_id_(std::move(worker_id)) {}

RemoteHeuristic::~RemoteHeuristic() {
  if (fell_back_ || client_ == nullptr) return;
  // Best effort: free the worker's copy of the problem.
  (void)client_->unload(spec_.problem_id, Deadline::in(std::chrono::seconds(1))).get();
}

double RemoteHeuristic::evaluate(const symbolic::State& s, std::span<const double> costs,
                                 std::span<const symbolic::FactId> facts, std::vector<double>& fact_costs,
                                 std::vector<symbolic::ActionId>* helpful) {
  if (!fell_back_) {
    const symbolic::State states[1] = {s};
    auto reply =
        client_
            ->evaluateWithFactCosts(spec_.problem_id, symbolic_rpc::HeuristicKind::kFF, states, costs, facts,
                                    Deadline::in(std::chrono::duration<double>(spec_.call_timeout_seconds)))
            .get();
    if (reply.isOk() && reply->size() == 1) {
      ++remote_evaluations_;
      ++remote_calls_;
      fact_costs = std::move((*reply)[0].fact_costs);
      if (helpful != nullptr) *helpful = std::move((*reply)[0].result.helpful_actions);
      return (*reply)[0].result.h;
    }
    fell_back_ = true;
    fallback_reason_ = reply.isOk() ? "malformed reply" : reply.status().toString();
    spdlog::warn("task worker {} failed ({}); the search goes on with the in-process heuristic", worker_id_,
                 fallback_reason_);
  }
  return local_->evaluate(s, costs, facts, fact_costs, helpful);
}

void RemoteHeuristic::evaluateBatch(std::span<const symbolic::State> states, std::span<const double> costs,
                                    std::span<const symbolic::FactId> facts, std::vector<double>& h,
                                    std::vector<std::vector<double>>& fact_costs) {
  if (states.empty()) {
    h.clear();
    fact_costs.clear();
    return;
  }
  if (!fell_back_) {
    auto reply =
        client_
            ->evaluateWithFactCosts(spec_.problem_id, symbolic_rpc::HeuristicKind::kFF, states, costs, facts,
                                    Deadline::in(std::chrono::duration<double>(spec_.call_timeout_seconds)))
            .get();
    if (reply.isOk() && reply->size() == states.size()) {
      ++remote_calls_;
      remote_evaluations_ += states.size();
      h.resize(states.size());
      fact_costs.resize(states.size());
      for (std::size_t i = 0; i < states.size(); ++i) {
        h[i] = (*reply)[i].result.h;
        fact_costs[i] = std::move((*reply)[i].fact_costs);
      }
      return;
    }
    fell_back_ = true;
    fallback_reason_ = reply.isOk() ? "malformed reply" : reply.status().toString();
    spdlog::warn("task worker {} failed ({}); the search goes on with the in-process heuristic", worker_id_,
                 fallback_reason_);
  }
  local_->evaluateBatch(states, costs, facts, h, fact_costs);
}

std::string RemoteHeuristic::describe() const {
  std::string d = "task worker " + worker_id_ + " (" + std::to_string(remote_evaluations_) +
                  " evaluations in " + std::to_string(remote_calls_) + " calls";
  if (fell_back_) d += "; fell back to in process: " + fallback_reason_;
  return d + ")";
}

}  // namespace asymov::coordinator
