// RoadmapWorkerApp: handlers of the roadmap service (idl/roadmap.idl) over the geometry and roadmap
// libraries, and their registration on an RpcServer.
#include "roadmap_worker_app.h"

#include <algorithm>
#include <cmath>

#include "asymov/core/diagnostics.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/idl/roadmapPubSubTypes.h"

namespace asymov::roadmap_worker {

namespace wire = asymov::roadmap_rpc;
using geometry::BodyId;
using geometry::kNoBody;
using geometry::PlacedBody;
using geometry::Pose2;
using transport::Bytes;
using transport::RequestContext;

namespace {

Pose2 fromWire(const wire::Pose& p) { return {p.x(), p.y(), p.yaw()}; }

wire::Pose toWire(const Pose2& p) {
  wire::Pose out;
  out.x(p.x);
  out.y(p.y);
  out.yaw(p.yaw);
  return out;
}

bool finite(const Pose2& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw); }

// `others` named on the wire -> placed bodies; INVALID_ARGUMENT naming an unknown body.
StatusOr<std::vector<PlacedBody>> othersFromWire(const geometry::CollisionWorld& world,
                                                 const std::vector<wire::PlacedBody>& others) {
  std::vector<PlacedBody> out;
  out.reserve(others.size());
  for (std::size_t i = 0; i < others.size(); ++i) {
    BodyId id = findBody(world, others[i].name());
    if (id == kNoBody) {
      return invalidArgument("others[" + std::to_string(i) + "]: no body named '" + others[i].name() + "'");
    }
    Pose2 pose = fromWire(others[i].pose());
    if (!finite(pose)) return invalidArgument("others[" + std::to_string(i) + "]: pose is not finite");
    out.push_back({id, pose});
  }
  return out;
}

Status noScene() { return failedPrecondition("no scene loaded (call load_scene first)"); }

}  // namespace

BodyId findBody(const geometry::CollisionWorld& world, const std::string& name) {
  if (name.empty()) return kNoBody;
  for (BodyId id = 0; id < world.bodyCount(); ++id) {
    if (world.bodyName(id) == name) return id;
  }
  return kNoBody;
}

roadmap::RoadmapSettings settingsFor(const geometry::RobotModel& robot, std::uint64_t seed) {
  roadmap::RoadmapSettings settings;
  settings.seed = seed;
  settings.steering = robot.steering;
  settings.turning_radius = robot.turning_radius > 0 ? robot.turning_radius : 1.0;
  return settings;
}

int firstInvalidWaypoint(const geometry::CollisionWorld& world, BodyId body, const std::vector<Pose2>& waypoints,
                         const std::vector<PlacedBody>& others, bool allow_grasp_overlap) {
  constexpr double kStep = 0.02;                // m
  constexpr double kYawStep = M_PI / 180.0;     // 1 degree
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    if (!world.isValid(body, waypoints[i], others, allow_grasp_overlap)) return static_cast<int>(i);
    if (i == 0) continue;
    const Pose2& a = waypoints[i - 1];
    const Pose2& b = waypoints[i];
    const double dyaw = geometry::normalizeAngle(b.yaw - a.yaw);
    const int steps = static_cast<int>(std::ceil(std::max(geometry::distance(a, b) / kStep, std::fabs(dyaw) / kYawStep)));
    for (int k = 1; k < steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      Pose2 p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), geometry::normalizeAngle(a.yaw + t * dyaw)};
      if (!world.isValid(body, p, others, allow_grasp_overlap)) return static_cast<int>(i);
    }
  }
  return -1;
}

StatusOr<std::unique_ptr<RoadmapWorkerApp>> RoadmapWorkerApp::create(std::shared_ptr<transport::Participant> participant,
                                                                     RoadmapWorkerOptions options) {
  auto app = std::make_unique<RoadmapWorkerApp>();
  transport::RpcServerOptions server_options;
  server_options.server_id = options.worker_id;
  server_options.worker_threads = options.threads;
  server_options.role = "roadmap";
  auto server = transport::RpcServer::create(std::move(participant), server_options);
  if (!server.isOk()) return server.status();
  RoadmapWorkerApp* self = app.get();
  auto bind = [self](auto method) {
    return [self, method](const RequestContext& context, const Bytes& payload) {
      return (self->*method)(context, payload);
    };
  };
  (*server)->registerHandler("load_scene", bind(&RoadmapWorkerApp::handleLoadScene));
  (*server)->registerHandler("extend", bind(&RoadmapWorkerApp::handleExtend));
  (*server)->registerHandler("path", bind(&RoadmapWorkerApp::handlePath));
  (*server)->registerHandler("validate_path", bind(&RoadmapWorkerApp::handleValidatePath));
  (*server)->registerHandler("status", bind(&RoadmapWorkerApp::handleStatus));
  app->server_ = std::move(*server);
  return app;
}

RoadmapWorkerApp::~RoadmapWorkerApp() { server_.reset(); }  // waits for running handlers first

std::shared_ptr<RoadmapWorkerApp::World> RoadmapWorkerApp::currentWorld() const {
  std::lock_guard<std::mutex> lock(world_mutex_);
  return world_;
}

std::size_t RoadmapWorkerApp::roadmapCount() const {
  auto world = currentWorld();
  if (!world) return 0;
  std::lock_guard<std::mutex> lock(world->roadmaps_mutex);
  return world->roadmaps.size();
}

StatusOr<std::shared_ptr<RoadmapWorkerApp::Entry>> RoadmapWorkerApp::roadmapFor(World& world, const std::string& robot,
                                                                              const std::string& object,
                                                                              bool reversed, std::uint64_t seed,
                                                                              bool create) {
  const geometry::RobotModel* model = world.scene.robot(robot);
  if (!model) return notFound(world.file_name + ": no robot named '" + robot + "'");
  BodyId body = world.collision->robotBody(robot);
  auto type = roadmap::RoadmapType::kTransit;
  if (!object.empty()) {
    if (!world.scene.object(object)) return notFound(world.file_name + ": no object named '" + object + "'");
    body = world.collision->composedBody(robot, object, reversed);
    if (body == kNoBody) {
      return invalidArgument(world.file_name + ": robot '" + robot + "' has no grasp for object '" + object + "'" +
                             (reversed ? " from the other end" : ""));
    }
    type = roadmap::RoadmapType::kTransfer;
  }
  std::lock_guard<std::mutex> lock(world.roadmaps_mutex);
  auto it = world.roadmaps.find(body);
  if (it != world.roadmaps.end()) return it->second;
  if (!create) {
    return failedPrecondition("no roadmap for '" + world.collision->bodyName(body) + "' yet (call extend first)");
  }
  auto entry = std::make_shared<Entry>();
  entry->roadmap = std::make_unique<roadmap::Roadmap>(world.collision, body, type, settingsFor(*model, seed));
  world.roadmaps.emplace(body, entry);
  return entry;
}

StatusOr<Bytes> RoadmapWorkerApp::handleLoadScene(const RequestContext& /*context*/, const Bytes& payload) {
  auto request = decodeMessage<wire::LoadSceneRequest>(payload, "load_scene");
  if (!request.isOk()) return request.status();
  Diagnostics diagnostics;
  auto scene = geometry::loadSceneFromString(request->yaml_text(), request->file_name(), diagnostics);
  if (!scene.isOk()) {
    return Status(scene.status().code(), diagnostics.empty() ? scene.status().message() : diagnostics.toString());
  }
  auto collision = geometry::CollisionWorld::create(*scene);
  if (!collision.isOk()) {
    return Status(collision.status().code(), request->file_name() + ": " + collision.status().message());
  }
  auto world = std::make_shared<World>();
  world->file_name = request->file_name();
  world->scene = std::move(*scene);
  world->collision = *collision;
  wire::LoadSceneReply reply;
  reply.protocol_version(transport::protocolVersion());
  reply.scene_name(world->file_name);
  reply.num_robots(static_cast<std::uint32_t>(world->scene.robots.size()));
  reply.num_objects(static_cast<std::uint32_t>(world->scene.objects.size()));
  {
    std::lock_guard<std::mutex> lock(world_mutex_);
    world_ = std::move(world);
  }
  return encodeMessage(reply);
}

StatusOr<Bytes> RoadmapWorkerApp::handleExtend(const RequestContext& context, const Bytes& payload) {
  auto request = decodeMessage<wire::ExtendRequest>(payload, "extend");
  if (!request.isOk()) return request.status();
  auto world = currentWorld();
  if (!world) return noScene();
  auto entry = roadmapFor(*world, request->robot(), request->object(), request->reversed(), request->seed(), true);
  if (!entry.isOk()) return entry.status();
  wire::ExtendReply reply;
  reply.protocol_version(transport::protocolVersion());
  {
    std::lock_guard<std::mutex> lock((*entry)->mutex);
    auto& rm = *(*entry)->roadmap;
    const int added = rm.extend(static_cast<int>(std::min<std::uint32_t>(request->n_nodes(), 1000000)), context.deadline);
    reply.nodes_added(static_cast<std::uint32_t>(added));
    reply.num_nodes(static_cast<std::uint32_t>(rm.numNodes()));
    reply.num_edges(static_cast<std::uint32_t>(rm.numEdges()));
  }
  if (context.deadline.cancelled()) return cancelled("extend cancelled");
  return encodeMessage(reply);
}

StatusOr<Bytes> RoadmapWorkerApp::handlePath(const RequestContext& context, const Bytes& payload) {
  auto request = decodeMessage<wire::PathRequest>(payload, "path");
  if (!request.isOk()) return request.status();
  auto world = currentWorld();
  if (!world) return noScene();
  auto entry = roadmapFor(*world, request->robot(), request->object(), request->reversed(), 0, false);
  if (!entry.isOk()) return entry.status();
  auto others = othersFromWire(*world->collision, request->others());
  if (!others.isOk()) return others.status();
  const Pose2 start_pose = fromWire(request->start());
  if (!finite(start_pose)) return invalidArgument("path: start pose is not finite");
  if (request->targets().empty()) return invalidArgument("path: no target poses");

  wire::PathReply reply;
  reply.protocol_version(transport::protocolVersion());
  reply.found(false);
  reply.length(0);
  std::lock_guard<std::mutex> lock((*entry)->mutex);
  auto& rm = *(*entry)->roadmap;
  auto start = rm.addNode(start_pose);
  std::vector<roadmap::NodeId> targets;
  for (std::size_t i = 0; i < request->targets().size(); ++i) {
    const Pose2 target = fromWire(request->targets()[i]);
    if (!finite(target)) return invalidArgument("path: targets[" + std::to_string(i) + "] is not finite");
    if (auto id = rm.addNode(target)) targets.push_back(*id);
  }
  if (start && !targets.empty()) {
    roadmap::QueryStats stats;
    auto path = rm.shortestPathToAny(*start, targets, *others, context.deadline, &stats);
    if (stats.deadline_hit) {
      return context.deadline.cancelled() ? cancelled("path cancelled") : deadlineExceeded("path: deadline expired");
    }
    if (path) {
      reply.found(true);
      reply.length(path->length);
      for (const auto& w : path->waypoints) reply.waypoints().push_back(toWire(w));
    }
  }
  reply.num_nodes(static_cast<std::uint32_t>(rm.numNodes()));
  reply.num_edges(static_cast<std::uint32_t>(rm.numEdges()));
  return encodeMessage(reply);
}

StatusOr<Bytes> RoadmapWorkerApp::handleValidatePath(const RequestContext& /*context*/, const Bytes& payload) {
  auto request = decodeMessage<wire::ValidatePathRequest>(payload, "validate_path");
  if (!request.isOk()) return request.status();
  auto world = currentWorld();
  if (!world) return noScene();
  const BodyId body = findBody(*world->collision, request->body());
  if (body == kNoBody) return notFound(world->file_name + ": no body named '" + request->body() + "'");
  auto others = othersFromWire(*world->collision, request->others());
  if (!others.isOk()) return others.status();
  std::vector<Pose2> waypoints;
  waypoints.reserve(request->waypoints().size());
  for (std::size_t i = 0; i < request->waypoints().size(); ++i) {
    waypoints.push_back(fromWire(request->waypoints()[i]));
    if (!finite(waypoints.back())) {
      return invalidArgument("validate_path: waypoints[" + std::to_string(i) + "] is not finite");
    }
  }
  const int first_invalid =
      firstInvalidWaypoint(*world->collision, body, waypoints, *others, request->allow_grasp_overlap());
  wire::ValidatePathReply reply;
  reply.protocol_version(transport::protocolVersion());
  reply.valid(first_invalid < 0);
  reply.first_invalid(first_invalid);
  return encodeMessage(reply);
}

StatusOr<Bytes> RoadmapWorkerApp::handleStatus(const RequestContext& /*context*/, const Bytes& payload) {
  auto request = decodeMessage<wire::StatusRequest>(payload, "status");
  if (!request.isOk()) return request.status();
  wire::StatusReply reply;
  reply.protocol_version(transport::protocolVersion());
  auto world = currentWorld();
  if (!world) return encodeMessage(reply);
  reply.scene_name(world->file_name);
  std::vector<std::shared_ptr<Entry>> entries;
  {
    std::lock_guard<std::mutex> lock(world->roadmaps_mutex);
    for (auto& [body, entry] : world->roadmaps) entries.push_back(entry);
  }
  for (auto& entry : entries) {
    std::lock_guard<std::mutex> lock(entry->mutex);
    const auto& rm = *entry->roadmap;
    wire::RoadmapStatus s;
    s.body(world->collision->bodyName(rm.body()));
    s.type(roadmap::roadmapTypeName(rm.type()));
    s.num_nodes(static_cast<std::uint32_t>(rm.numNodes()));
    s.num_edges(static_cast<std::uint32_t>(rm.numEdges()));
    s.memory_bytes(rm.memoryBytes());
    reply.roadmaps().push_back(s);
  }
  return encodeMessage(reply);
}

}  // namespace asymov::roadmap_worker
