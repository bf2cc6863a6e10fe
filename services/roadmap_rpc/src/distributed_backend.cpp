// DistributedRoadmapBackend: grow requests through the WorkerPool, snapshots into the local copies,
// local fallback, and the spread validation of the final plan.
#include "asymov/roadmap_rpc/distributed_backend.h"

#include <spdlog/spdlog.h>

#include <vector>

#include "asymov/roadmap_rpc/roadmap_codec.h"

namespace asymov::roadmap_rpc {

DistributedRoadmapBackend::DistributedRoadmapBackend(std::shared_ptr<WorkerPool> pool, CancelToken cancel,
                                                     std::chrono::milliseconds request_timeout)
    : pool_(std::move(pool)), cancel_(std::move(cancel)), request_timeout_(request_timeout) {}

Deadline DistributedRoadmapBackend::limit(const Deadline& deadline) const {
  Deadline d = Deadline(deadline.at(), cancel_).within(request_timeout_);
  return d;
}

PoolRequest DistributedRoadmapBackend::growRequest(const roadmap::RoadmapSpec& spec, const BodyState& state,
                                                   const roadmap::Roadmap* map, int n_nodes,
                                                   Priority priority, const Deadline& deadline) const {
  GrowRequest request;
  request.protocol_version(transport::protocolVersion());
  request.body(spec.body_name);
  request.transfer(spec.type == roadmap::RoadmapType::kTransfer);
  request.settings(settingsToWire(spec.settings));
  request.base_hash(state.hash);
  request.base_nodes(static_cast<std::uint32_t>(state.snapshot_nodes));
  if (map != nullptr) {
    for (std::size_t i = state.snapshot_nodes; i < map->numNodes(); ++i) {
      request.inserted().push_back(poseToWire(map->node(static_cast<roadmap::NodeId>(i))));
    }
  }
  request.n_nodes(static_cast<std::uint32_t>(std::max(n_nodes, 0)));
  PoolRequest out;
  out.method = kGrowMethod;
  out.payload = encodeMessage(request);
  if (state.hash != 0) {
    request.base_snapshot(state.snapshot);
    out.payload_elsewhere = encodeMessage(request);
  }
  out.affinity = spec.name;
  out.priority = priority;
  out.deadline = limit(deadline);
  return out;
}

StatusOr<std::unique_ptr<roadmap::Roadmap>> DistributedRoadmapBackend::accept(
    const roadmap::RoadmapSpec& spec, BodyState& state, const PoolResponse& response,
    std::uint32_t* nodes_added) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    resent_ += response.attempts > 1 ? static_cast<std::uint64_t>(response.attempts - 1) : 0;
  }
  if (!response.payload.isOk()) return response.payload.status();
  auto reply = decodeMessage<GrowReply>(*response.payload, "grow reply");
  if (!reply.isOk()) return reply.status();
  Bytes snapshot(reply->snapshot().begin(), reply->snapshot().end());
  auto map = roadmapFromSnapshot(snapshot, spec.world, spec.body, spec.type, spec.settings);
  if (!map.isOk())
    return Status(map.status().code(),
                  "snapshot from worker " + response.worker + ": " + map.status().message());
  if ((*map)->numNodes() != reply->num_nodes()) {
    return Status(StatusCode::kDataLoss, "snapshot from worker " + response.worker + " has " +
                                             std::to_string((*map)->numNodes()) + " nodes, the reply says " +
                                             std::to_string(reply->num_nodes()));
  }
  state.hash = reply->history_hash();
  state.snapshot_nodes = (*map)->numNodes();
  state.snapshot = std::move(snapshot);
  if (nodes_added) *nodes_added = reply->nodes_added();
  std::lock_guard<std::mutex> lock(mutex_);
  ++sources_[reply->source()];
  ++per_worker_[response.worker];
  return map;
}

void DistributedRoadmapBackend::prefetch(const std::vector<roadmap::RoadmapSpec>& specs, int n_nodes) {
  for (const auto& spec : specs) {
    BodyState& state = bodies_[spec.name];
    if (state.prefetch || state.hash != 0) continue;
    state.prefetch =
        pool_->submit(growRequest(spec, state, nullptr, n_nodes, Priority::kBackground, Deadline::never()));
    std::lock_guard<std::mutex> lock(mutex_);
    ++grow_requests_;
    ++prefetched_;
  }
}

std::unique_ptr<roadmap::Roadmap> DistributedRoadmapBackend::create(const roadmap::RoadmapSpec& spec,
                                                                    int n_nodes, const Deadline& deadline) {
  BodyState& state = bodies_[spec.name];
  const auto start = Clock::now();
  std::shared_ptr<WorkerPool::Ticket> ticket = std::move(state.prefetch);
  if (ticket) {
    pool_->promote(ticket);
  } else if (!state.local) {
    ticket = pool_->submit(growRequest(spec, state, nullptr, n_nodes, Priority::kUrgent, deadline));
    std::lock_guard<std::mutex> lock(mutex_);
    ++grow_requests_;
  }
  Status why = failedPrecondition("grown locally");
  if (ticket) {
    auto response = WorkerPool::wait(ticket);
    auto map = accept(spec, state, response, nullptr);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      wait_seconds_ += std::chrono::duration<double>(Clock::now() - start).count();
    }
    if (map.isOk()) return std::move(*map);
    why = map.status();
  }
  spdlog::warn("distributed roadmaps: {} grown locally: {}", spec.name, why.toString());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++local_fallbacks_;
  }
  state.local = true;
  return roadmap::EmbeddedRoadmapBackend().create(spec, n_nodes, deadline);
}

int DistributedRoadmapBackend::extend(const roadmap::RoadmapSpec& spec,
                                      std::unique_ptr<roadmap::Roadmap>& map, int n_nodes,
                                      const Deadline& deadline) {
  BodyState& state = bodies_[spec.name];
  if (!state.local && state.hash != 0) {
    const auto start = Clock::now();
    auto ticket = pool_->submit(growRequest(spec, state, map.get(), n_nodes, Priority::kUrgent, deadline));
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++grow_requests_;
    }
    auto response = WorkerPool::wait(ticket);
    std::uint32_t added = 0;
    auto grown = accept(spec, state, response, &added);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      wait_seconds_ += std::chrono::duration<double>(Clock::now() - start).count();
    }
    if (grown.isOk()) {
      map = std::move(*grown);
      return static_cast<int>(added);
    }
    spdlog::warn("distributed roadmaps: {} extended locally from now on: {}", spec.name,
                 grown.status().toString());
    std::lock_guard<std::mutex> lock(mutex_);
    ++local_fallbacks_;
  }
  // The local copy holds the same state (its sampler continues where the worker's stopped).
  state.local = true;
  return map->extend(n_nodes, deadline);
}

Status DistributedRoadmapBackend::validatePlan(const plan::PlanFile& plan, nlohmann::json& statistics) {
  struct Check {
    std::string label;
    std::shared_ptr<WorkerPool::Ticket> ticket;
  };
  std::vector<Check> checks;
  const Deadline deadline = Deadline::in(std::chrono::seconds(60), cancel_);
  for (const auto& action : plan.actions) {
    for (const auto& motion : action.motions) {
      ValidatePathRequest request;
      request.protocol_version(transport::protocolVersion());
      request.body(motion.body);
      for (const auto& w : motion.waypoints) request.waypoints().push_back(poseToWire({w.x, w.y, w.yaw}));
      request.allow_grasp_overlap(true);
      PoolRequest pool_request;
      pool_request.method = kValidatePathMethod;
      pool_request.payload = encodeMessage(request);
      pool_request.deadline = deadline;
      checks.push_back({"action " + std::to_string(action.index) + " " + motion.body,
                        pool_->submit(std::move(pool_request))});
    }
  }
  std::size_t valid = 0, unchecked = 0;
  std::vector<std::string> invalid;
  std::map<std::string, std::uint64_t> by_worker;
  for (auto& check : checks) {
    auto response = WorkerPool::wait(check.ticket);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      resent_ += response.attempts > 1 ? static_cast<std::uint64_t>(response.attempts - 1) : 0;
    }
    if (!response.payload.isOk()) {
      ++unchecked;
      spdlog::warn("distributed validation: {} not checked: {}", check.label,
                   response.payload.status().toString());
      continue;
    }
    auto reply = decodeMessage<ValidatePathReply>(*response.payload, "validate_path reply");
    if (!reply.isOk()) {
      ++unchecked;
      continue;
    }
    ++by_worker[response.worker];
    if (reply->valid()) {
      ++valid;
    } else {
      invalid.push_back(check.label + " (waypoint " + std::to_string(reply->first_invalid()) + ")");
    }
  }
  statistics["remote_validation"] = {{"paths", checks.size()},
                                     {"valid", valid},
                                     {"invalid", invalid.size()},
                                     {"unchecked", unchecked},
                                     {"by_worker", by_worker}};
  if (!invalid.empty()) {
    std::string text;
    for (const auto& s : invalid) text += (text.empty() ? "" : ", ") + s;
    return internalError("roadmap workers found invalid trajectories: " + text);
  }
  return Status::ok();
}

nlohmann::json DistributedRoadmapBackend::statistics() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {{"grow_requests", grow_requests_},
          {"resent_requests", resent_},
          {"prefetched", prefetched_},
          {"sources", sources_},
          {"roadmaps_by_worker", per_worker_},
          {"local_fallbacks", local_fallbacks_},
          {"seconds_waiting_for_workers", wait_seconds_},
          {"pool_since_start", pool_->statistics()}};
}

}  // namespace asymov::roadmap_rpc
