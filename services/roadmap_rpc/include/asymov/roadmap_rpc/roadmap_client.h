// RoadmapClient: the caller's side of one roadmap worker (asymov-roadmap-worker) over DDS — typed
// calls for load_scene, grow, validate_path, status, grasp_set and placement_set (idl/roadmap.idl). Every
// call takes a deadline and returns the worker's status (UNAVAILABLE when it is lost, DEADLINE_EXCEEDED, or
// its own error such as INVALID_ARGUMENT with the scene diagnostics). The WorkerPool drives many workers;
// this client is for tools and tests that talk to one.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/idl/roadmap.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/rpc_client.h"

namespace asymov::roadmap_rpc {

// A worker's status: its roadmaps and how its grow requests were served.
struct WorkerStatus {
  std::string scene_name;
  std::vector<RoadmapStatus> roadmaps;
  std::uint64_t grow_requests = 0, grow_reused = 0, grow_loaded = 0, validations = 0;
  std::uint32_t stored_states = 0;
};

class RoadmapClient {
 public:
  static StatusOr<std::unique_ptr<RoadmapClient>> create(std::shared_ptr<transport::Participant> participant,
                                                         const std::string& worker_id);
  Status waitForWorker(const Deadline& deadline);

  StatusOr<LoadSceneReply> loadScene(const std::string& file_name, const std::string& yaml_text,
                                     const Deadline& deadline);
  StatusOr<GrowReply> grow(const GrowRequest& request, const Deadline& deadline);
  StatusOr<ValidatePathReply> validatePath(const ValidatePathRequest& request, const Deadline& deadline);
  StatusOr<WorkerStatus> status(const Deadline& deadline);
  StatusOr<GraspSetReply> graspSet(const GraspSetRequest& request, const Deadline& deadline);
  StatusOr<PlacementSetReply> placementSet(const PlacementSetRequest& request, const Deadline& deadline);

 private:
  explicit RoadmapClient(std::unique_ptr<transport::RpcClient> client) : client_(std::move(client)) {}
  std::unique_ptr<transport::RpcClient> client_;
};

}  // namespace asymov::roadmap_rpc
