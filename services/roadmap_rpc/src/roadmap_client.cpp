// RoadmapClient: typed calls on one roadmap worker's RpcClient.
#include "asymov/roadmap_rpc/roadmap_client.h"

#include "asymov/roadmap_rpc/roadmap_codec.h"

namespace asymov::roadmap_rpc {

namespace {

template <typename Reply, typename Request>
StatusOr<Reply> callTyped(transport::RpcClient& client, const char* method, const Request& request,
                          const Deadline& deadline) {
  auto reply = client.call(method, encodeMessage(request), deadline).get();
  if (!reply.status.isOk()) return reply.status;
  return decodeMessage<Reply>(reply.payload, std::string(method) + " reply");
}

}  // namespace

StatusOr<std::unique_ptr<RoadmapClient>> RoadmapClient::create(
    std::shared_ptr<transport::Participant> participant, const std::string& worker_id) {
  transport::RpcClientOptions options;
  options.server_id = worker_id;
  options.flush_delay = std::chrono::microseconds(0);
  auto client = transport::RpcClient::create(std::move(participant), options);
  if (!client.isOk()) return client.status();
  return std::unique_ptr<RoadmapClient>(new RoadmapClient(std::move(*client)));
}

Status RoadmapClient::waitForWorker(const Deadline& deadline) { return client_->waitForServer(deadline); }

StatusOr<LoadSceneReply> RoadmapClient::loadScene(const std::string& file_name, const std::string& yaml_text,
                                                  const Deadline& deadline) {
  LoadSceneRequest request;
  request.protocol_version(transport::protocolVersion());
  request.file_name(file_name);
  request.yaml_text(yaml_text);
  return callTyped<LoadSceneReply>(*client_, kLoadSceneMethod, request, deadline);
}

StatusOr<GrowReply> RoadmapClient::grow(const GrowRequest& request, const Deadline& deadline) {
  return callTyped<GrowReply>(*client_, kGrowMethod, request, deadline);
}

StatusOr<ValidatePathReply> RoadmapClient::validatePath(const ValidatePathRequest& request,
                                                        const Deadline& deadline) {
  return callTyped<ValidatePathReply>(*client_, kValidatePathMethod, request, deadline);
}

StatusOr<GraspSetReply> RoadmapClient::graspSet(const GraspSetRequest& request, const Deadline& deadline) {
  return callTyped<GraspSetReply>(*client_, kGraspSetMethod, request, deadline);
}

StatusOr<PlacementSetReply> RoadmapClient::placementSet(const PlacementSetRequest& request,
                                                        const Deadline& deadline) {
  return callTyped<PlacementSetReply>(*client_, kPlacementSetMethod, request, deadline);
}

StatusOr<WorkerStatus> RoadmapClient::status(const Deadline& deadline) {
  StatusRequest request;
  request.protocol_version(transport::protocolVersion());
  auto reply = callTyped<StatusReply>(*client_, kStatusMethod, request, deadline);
  if (!reply.isOk()) return reply.status();
  WorkerStatus out;
  out.scene_name = reply->scene_name();
  out.roadmaps = reply->roadmaps();
  out.grow_requests = reply->grow_requests();
  out.grow_reused = reply->grow_reused();
  out.grow_loaded = reply->grow_loaded();
  out.validations = reply->validations();
  out.stored_states = reply->stored_states();
  return out;
}

}  // namespace asymov::roadmap_rpc
