// RoadmapWorkerApp: handlers of the roadmap service (idl/roadmap.idl) over the geometry and roadmap
// libraries, and their registration on an RpcServer.
#include "roadmap_worker_app.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "asymov/core/diagnostics.h"
#include "asymov/geometry/scene_files.h"
#include "asymov/geometry/scene_limits.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/idl/roadmapPubSubTypes.h"
#include "asymov/roadmap_rpc/roadmap_codec.h"
#include "asymov/roadmap_rpc/scene_files_wire.h"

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

bool footprintInside(const geometry::ObjectModel& object, const Pose2& pose, const geometry::Region& r) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  for (const auto& shape : object.shapes) {
    double hx = shape.size_x / 2, hy = shape.size_y / 2;
    if (shape.kind != geometry::Shape::Kind::kBox) hx = hy = shape.size_x;  // radius
    const double so = std::sin(shape.offset.yaw), co = std::cos(shape.offset.yaw);
    for (int k = 0; k < 4; ++k) {
      const double lx = (k & 1 ? hx : -hx), ly = (k & 2 ? hy : -hy);
      const double bx = shape.offset.x + co * lx - so * ly, by = shape.offset.y + so * lx + co * ly;
      if (!r.contains(pose.x + c * bx - s * by, pose.y + s * bx + c * by)) return false;
    }
  }
  return true;
}

int firstInvalidWaypoint(const geometry::CollisionWorld& world, BodyId body,
                         const std::vector<Pose2>& waypoints, const std::vector<PlacedBody>& others,
                         bool allow_grasp_overlap, const Deadline& deadline) {
  constexpr double kStep = 0.02;             // m
  constexpr double kYawStep = M_PI / 180.0;  // 1 degree
  std::uint64_t checks = 0;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    if ((++checks & 255u) == 0 && deadline.expired()) return kDeadlineReached;
    if (!world.isValid(body, waypoints[i], others, allow_grasp_overlap)) return static_cast<int>(i);
    if (i == 0) continue;
    const Pose2& a = waypoints[i - 1];
    const Pose2& b = waypoints[i];
    const double dyaw = geometry::normalizeAngle(b.yaw - a.yaw);
    const int steps =
        static_cast<int>(std::ceil(std::max(geometry::distance(a, b) / kStep, std::fabs(dyaw) / kYawStep)));
    for (int k = 1; k < steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      Pose2 p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), geometry::normalizeAngle(a.yaw + t * dyaw)};
      if (!world.isValid(body, p, others, allow_grasp_overlap)) return static_cast<int>(i);
      if ((++checks & 255u) == 0 && deadline.expired()) return kDeadlineReached;
    }
  }
  return -1;
}

StatusOr<std::unique_ptr<RoadmapWorkerApp>> RoadmapWorkerApp::create(
    std::shared_ptr<transport::Participant> participant, RoadmapWorkerOptions options) {
  auto app = std::make_unique<RoadmapWorkerApp>(options);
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
  (*server)->registerHandler("grow", bind(&RoadmapWorkerApp::handleGrow));
  (*server)->registerHandler("path", bind(&RoadmapWorkerApp::handlePath));
  (*server)->registerHandler("validate_path", bind(&RoadmapWorkerApp::handleValidatePath));
  (*server)->registerHandler("status", bind(&RoadmapWorkerApp::handleStatus));
  (*server)->registerHandler("grasp_set", bind(&RoadmapWorkerApp::handleGraspSet));
  (*server)->registerHandler("placement_set", bind(&RoadmapWorkerApp::handlePlacementSet));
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
  return world->roadmaps.size() + world->live.size();
}

StatusOr<std::shared_ptr<RoadmapWorkerApp::Entry>> RoadmapWorkerApp::roadmapFor(
    World& world, const std::string& robot, const std::string& object, bool reversed, std::uint64_t seed,
    bool create) {
  const geometry::RobotModel* model = world.scene.robot(robot);
  if (!model) return notFound(world.file_name + ": no robot named '" + robot + "'");
  BodyId body = world.collision->robotBody(robot);
  auto type = roadmap::RoadmapType::kTransit;
  if (!object.empty()) {
    if (!world.scene.object(object)) return notFound(world.file_name + ": no object named '" + object + "'");
    body = world.collision->composedBody(robot, object, reversed);
    if (body == kNoBody) {
      return invalidArgument(world.file_name + ": robot '" + robot + "' has no grasp for object '" + object +
                             "'" + (reversed ? " from the other end" : ""));
    }
    type = roadmap::RoadmapType::kTransfer;
  }
  std::lock_guard<std::mutex> lock(world.roadmaps_mutex);
  auto it = world.roadmaps.find(body);
  if (it != world.roadmaps.end()) return it->second;
  if (!create) {
    return failedPrecondition("no roadmap for '" + world.collision->bodyName(body) +
                              "' yet (call extend first)");
  }
  auto entry = std::make_shared<Entry>();
  entry->roadmap = std::make_unique<roadmap::Roadmap>(world.collision, body, type, settingsFor(*model, seed));
  world.roadmaps.emplace(body, entry);
  return entry;
}

StatusOr<Bytes> RoadmapWorkerApp::handleLoadScene(const RequestContext& /*context*/, const Bytes& payload) {
  auto request = decodeMessage<wire::LoadSceneRequest>(payload, "load_scene");
  if (!request.isOk()) return request.status();
  if (auto current = currentWorld(); current && current->file_name == request->file_name() &&
                                     current->yaml_text == request->yaml_text() &&
                                     current->files == request->files()) {
    // The same scene again (a new request, a restarted coordinator): keep the roadmaps.
    wire::LoadSceneReply reply;
    reply.protocol_version(transport::protocolVersion());
    reply.scene_name(current->file_name);
    reply.num_robots(static_cast<std::uint32_t>(current->scene.robots.size()));
    reply.num_objects(static_cast<std::uint32_t>(current->scene.objects.size()));
    return encodeMessage(reply);
  }
  auto world = std::make_shared<World>();
  // The files the scene reads go into a private folder, the scene is read as if it lay there.
  std::string load_as = request->file_name();
  if (!request->files().empty()) {
    world->files_dir =
        std::filesystem::temp_directory_path() / ("asymov-roadmap-worker-" + std::to_string(::getpid()) +
                                                  "-scene-" + std::to_string(scene_loads_.fetch_add(1)));
    if (Status st = geometry::writeSceneFiles(world->files_dir, wire::sceneFilesFromWire(request->files()));
        !st.isOk()) {
      return Status(st.code(), request->file_name() + ": " + st.message());
    }
    load_as = (world->files_dir / std::filesystem::path(request->file_name()).filename()).string();
  }
  Diagnostics diagnostics;
  auto scene = geometry::loadSceneFromString(request->yaml_text(), load_as, diagnostics);
  if (!scene.isOk()) {
    return Status(scene.status().code(),
                  diagnostics.empty() ? scene.status().message() : diagnostics.toString());
  }
  auto collision = geometry::CollisionWorld::create(*scene);
  if (!collision.isOk()) {
    return Status(collision.status().code(), request->file_name() + ": " + collision.status().message());
  }
  world->file_name = request->file_name();
  world->yaml_text = request->yaml_text();
  world->files = request->files();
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
  auto entry =
      roadmapFor(*world, request->robot(), request->object(), request->reversed(), request->seed(), true);
  if (!entry.isOk()) return entry.status();
  wire::ExtendReply reply;
  reply.protocol_version(transport::protocolVersion());
  {
    std::lock_guard<std::mutex> lock((*entry)->mutex);
    auto& rm = *(*entry)->roadmap;
    const int added =
        rm.extend(static_cast<int>(std::min<std::uint32_t>(request->n_nodes(), 1000000)), context.deadline);
    reply.nodes_added(static_cast<std::uint32_t>(added));
    reply.num_nodes(static_cast<std::uint32_t>(rm.numNodes()));
    reply.num_edges(static_cast<std::uint32_t>(rm.numEdges()));
  }
  if (context.deadline.cancelled()) return cancelled("extend cancelled");
  return encodeMessage(reply);
}

std::string RoadmapWorkerApp::statePath(std::uint64_t hash) const {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.asyrm", static_cast<unsigned long long>(hash));
  return (std::filesystem::path(options_.roadmap_dir) / name).string();
}

void RoadmapWorkerApp::storeState(std::uint64_t hash, StoredState state) {
  if (!options_.roadmap_dir.empty()) {
    // Atomic write (tmp + rename), the same bytes Roadmap::save writes.
    const std::string path = statePath(hash);
    const std::string tmp = path + ".tmp";
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(state.snapshot.data()),
              static_cast<std::streamsize>(state.snapshot.size()));
    out.close();
    std::error_code error;
    if (out) std::filesystem::rename(tmp, path, error);
    if (!out || error) spdlog::warn("roadmap worker: cannot persist roadmap state to {}", path);
  }
  std::lock_guard<std::mutex> lock(states_mutex_);
  if (states_.count(hash) == 0) state_order_.push_back(hash);
  states_[hash] = std::move(state);
  while (states_.size() > std::max<std::size_t>(options_.max_stored_states, 1)) {
    states_.erase(state_order_.front());
    state_order_.erase(state_order_.begin());
  }
}

std::optional<RoadmapWorkerApp::StoredState> RoadmapWorkerApp::storedState(std::uint64_t hash) {
  std::lock_guard<std::mutex> lock(states_mutex_);
  auto it = states_.find(hash);
  if (it == states_.end()) return std::nullopt;
  return it->second;
}

StatusOr<Bytes> RoadmapWorkerApp::handleGrow(const RequestContext& context, const Bytes& payload) {
  auto request = decodeMessage<wire::GrowRequest>(payload, "grow");
  if (!request.isOk()) return request.status();
  ++grow_requests_;
  auto world = currentWorld();
  if (!world) return noScene();
  const BodyId body = findBody(*world->collision, request->body());
  if (body == kNoBody) return notFound(world->file_name + ": no body named '" + request->body() + "'");
  const roadmap::RoadmapSettings settings = roadmap_rpc::settingsFromWire(request->settings());
  if (Status st = roadmap_rpc::checkSettings(settings); !st.isOk()) return st;
  const double diagonal = world->scene.bounds.diagonal();
  // Edges longer than twice the bounds' diagonal never help, and each costs length / resolution
  // collision checks (a fuzzed 6e175 m radius with a 5e117 m turning radius took 37 s).
  if (settings.connection_radius > 2 * diagonal) {
    return invalidArgument("grow: settings.connection_radius " + std::to_string(settings.connection_radius) +
                           " exceeds twice the diagonal of the bounds of " + world->file_name + " (" +
                           std::to_string(2 * diagonal) + ")");
  }
  if (settings.steering == geometry::Steering::kReedsShepp) {
    const double min_radius = geometry::minTurningRadius(diagonal);
    if (settings.turning_radius < min_radius) {
      return invalidArgument("grow: settings.turning_radius " + std::to_string(settings.turning_radius) +
                             " is below " + std::to_string(min_radius) + " for the bounds of " +
                             world->file_name);
    }
  }
  const auto type = request->transfer() ? roadmap::RoadmapType::kTransfer : roadmap::RoadmapType::kTransit;
  std::vector<Pose2> inserted;
  inserted.reserve(request->inserted().size());
  for (std::size_t i = 0; i < request->inserted().size(); ++i) {
    inserted.push_back(fromWire(request->inserted()[i]));
    if (!finite(inserted.back()))
      return invalidArgument("grow: inserted[" + std::to_string(i) + "] is not finite");
  }
  const auto n_nodes = std::min<std::uint32_t>(request->n_nodes(), 1000000);

  std::unique_ptr<roadmap::Roadmap> map;
  std::uint64_t base = request->base_hash();
  if (base == 0) {
    map = std::make_unique<roadmap::Roadmap>(world->collision, body, type, settings);
    base = map->persistenceKey();
  }
  const std::uint64_t hash = roadmap_rpc::nextHistoryHash(base, inserted, n_nodes);
  auto reply_with = [&](const StoredState& state, const char* source) {
    wire::GrowReply reply;
    reply.protocol_version(transport::protocolVersion());
    reply.history_hash(hash);
    reply.nodes_added(state.nodes_added);
    reply.num_nodes(state.num_nodes);
    reply.num_edges(state.num_edges);
    reply.source(source);
    reply.snapshot(state.snapshot);
    return encodeMessage(reply);
  };
  auto load = [&](const Bytes& bytes) {
    return roadmap_rpc::roadmapFromSnapshot(bytes, world->collision, body, type, settings);
  };
  auto read_file = [](const std::string& path) -> std::optional<Bytes> {
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  // 1. This state was served before (a repeated request: a restarted coordinator).
  if (auto state = storedState(hash)) {
    ++grow_reused_;
    return reply_with(*state, "memory");
  }
  if (!options_.roadmap_dir.empty()) {
    if (auto bytes = read_file(statePath(hash))) {
      auto loaded = load(*bytes);
      if (loaded.isOk()) {
        StoredState state{std::move(*bytes), 0, static_cast<std::uint32_t>((*loaded)->numNodes()),
                          static_cast<std::uint32_t>((*loaded)->numEdges())};
        if (auto base_state = storedState(request->base_hash())) {
          state.nodes_added = state.num_nodes - std::min(state.num_nodes, base_state->num_nodes);
        } else {
          state.nodes_added =
              state.num_nodes -
              std::min<std::uint32_t>(state.num_nodes,
                                      request->base_nodes() + static_cast<std::uint32_t>(inserted.size()));
        }
        ++grow_reused_;
        ++grow_loaded_;
        {
          std::lock_guard<std::mutex> lock(world->roadmaps_mutex);
          world->live[hash] = std::move(*loaded);
        }
        storeState(hash, state);
        return reply_with(state, "file");
      }
      spdlog::warn("roadmap worker: ignoring persisted roadmap {}: {}", statePath(hash),
                   loaded.status().toString());
    }
  }
  // 2. The base state: live here, stored here, persisted, or sent along.
  const char* source = "grown";
  if (!map) {
    {
      std::lock_guard<std::mutex> lock(world->roadmaps_mutex);
      auto it = world->live.find(base);
      if (it != world->live.end()) {
        map = std::move(it->second);
        world->live.erase(it);
      }
    }
    std::optional<Bytes> bytes;
    if (!map) {
      if (auto state = storedState(base))
        bytes = state->snapshot;
      else if (!options_.roadmap_dir.empty())
        bytes = read_file(statePath(base));
      if (!bytes && !request->base_snapshot().empty()) {
        bytes = Bytes(request->base_snapshot().begin(), request->base_snapshot().end());
        source = "snapshot";
      }
      if (!bytes) {
        return notFound("grow: roadmap state " + std::to_string(base) + " of '" + request->body() +
                        "' is unknown to this worker (send base_snapshot)");
      }
      auto loaded = load(*bytes);
      if (!loaded.isOk())
        return Status(loaded.status().code(), "grow: base roadmap: " + loaded.status().message());
      map = std::move(*loaded);
      ++grow_loaded_;
    }
    if (map->numNodes() != request->base_nodes()) {
      return failedPrecondition("grow: base roadmap of '" + request->body() + "' has " +
                                std::to_string(map->numNodes()) + " nodes, the request says " +
                                std::to_string(request->base_nodes()));
    }
  }
  if (options_.grow_delay_ms > 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(options_.grow_delay_ms));
  // 3. Replay the coordinator's insertions, then grow.
  for (const auto& q : inserted) map->addNode(q);
  const std::size_t before = map->numNodes();
  map->extend(static_cast<int>(n_nodes), context.deadline);
  if (context.deadline.expired()) {
    // A partial growth is not the state the hash names: never keep or serve it.
    return context.deadline.cancelled() ? cancelled("grow cancelled")
                                        : deadlineExceeded("grow: deadline expired");
  }
  auto snapshot = roadmap_rpc::snapshotBytes(*map);
  if (!snapshot.isOk()) return snapshot.status();
  StoredState state{std::move(*snapshot), static_cast<std::uint32_t>(map->numNodes() - before),
                    static_cast<std::uint32_t>(map->numNodes()), static_cast<std::uint32_t>(map->numEdges())};
  storeState(hash, state);
  {
    std::lock_guard<std::mutex> lock(world->roadmaps_mutex);
    world->live[hash] = std::move(map);
  }
  return reply_with(state, source);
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
      return context.deadline.cancelled() ? cancelled("path cancelled")
                                          : deadlineExceeded("path: deadline expired");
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

StatusOr<Bytes> RoadmapWorkerApp::handleValidatePath(const RequestContext& context, const Bytes& payload) {
  auto request = decodeMessage<wire::ValidatePathRequest>(payload, "validate_path");
  if (!request.isOk()) return request.status();
  ++validations_;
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
  const int first_invalid = firstInvalidWaypoint(*world->collision, body, waypoints, *others,
                                                 request->allow_grasp_overlap(), context.deadline);
  if (first_invalid == kDeadlineReached) {
    return deadlineExceeded("validate_path: the deadline passed after checking part of " +
                            std::to_string(waypoints.size()) + " waypoints");
  }
  wire::ValidatePathReply reply;
  reply.protocol_version(transport::protocolVersion());
  reply.valid(first_invalid < 0);
  reply.first_invalid(first_invalid);
  return encodeMessage(reply);
}

StatusOr<Bytes> RoadmapWorkerApp::handleGraspSet(const RequestContext& /*context*/, const Bytes& payload) {
  auto request = decodeMessage<wire::GraspSetRequest>(payload, "grasp_set");
  if (!request.isOk()) return request.status();
  auto world = currentWorld();
  if (!world) return noScene();
  const geometry::GraspModel* grasp = world->scene.grasp(request->robot(), request->object());
  if (grasp == nullptr) {
    return notFound(world->file_name + ": no grasp of object '" + request->object() + "' by robot '" +
                    request->robot() + "'");
  }
  auto entry = roadmapFor(*world, request->robot(), "", false, 0, false);
  if (!entry.isOk()) return entry.status();
  auto others = othersFromWire(*world->collision, request->others());
  if (!others.isOk()) return others.status();
  const Pose2 object_pose = fromWire(request->object_pose());
  if (!finite(object_pose)) return invalidArgument("grasp_set: object_pose is not finite");
  const BodyId object_body = world->collision->objectBody(request->object());
  others->push_back({object_body, object_pose});
  const BodyId robot_body = world->collision->robotBody(request->robot());
  wire::GraspSetReply reply;
  reply.protocol_version(transport::protocolVersion());
  std::lock_guard<std::mutex> lock((*entry)->mutex);
  auto& rm = *(*entry)->roadmap;
  for (bool reversed : {false, true}) {
    if (reversed && !grasp->both_ends) continue;
    Pose2 held = object_pose;
    if (reversed) held.yaw = geometry::normalizeAngle(held.yaw + M_PI);
    // object = robot ∘ object_in_robot  =>  robot = object ∘ object_in_robot⁻¹
    const Pose2 q = held.compose(grasp->object_in_robot.inverse());
    if (!world->collision->isValid(robot_body, q, *others, true)) continue;
    auto node = rm.addNode(q);
    if (!node) continue;
    reply.nodes().push_back(*node);
    reply.robot_poses().push_back(toWire(rm.node(*node)));
    reply.reversed().push_back(reversed);
  }
  reply.num_nodes(static_cast<std::uint32_t>(rm.numNodes()));
  return encodeMessage(reply);
}

StatusOr<Bytes> RoadmapWorkerApp::handlePlacementSet(const RequestContext& context, const Bytes& payload) {
  auto request = decodeMessage<wire::PlacementSetRequest>(payload, "placement_set");
  if (!request.isOk()) return request.status();
  auto world = currentWorld();
  if (!world) return noScene();
  const geometry::GraspModel* grasp = world->scene.grasp(request->robot(), request->object());
  const geometry::ObjectModel* object = world->scene.object(request->object());
  if (grasp == nullptr || object == nullptr) {
    return notFound(world->file_name + ": no grasp of object '" + request->object() + "' by robot '" +
                    request->robot() + "'");
  }
  auto entry = roadmapFor(*world, request->robot(), request->object(), request->reversed(), 0, false);
  if (!entry.isOk()) return entry.status();
  auto others = othersFromWire(*world->collision, request->others());
  if (!others.isOk()) return others.status();
  const BodyId object_body = world->collision->objectBody(request->object());
  const std::uint32_t max_nodes = request->max_nodes() == 0 ? 1000000 : request->max_nodes();
  wire::PlacementSetReply reply;
  reply.protocol_version(transport::protocolVersion());
  std::uint32_t checked = 0;
  std::lock_guard<std::mutex> lock((*entry)->mutex);
  const auto& rm = *(*entry)->roadmap;
  for (std::size_t i = 0; i < rm.numNodes() && reply.nodes().size() < max_nodes; ++i) {
    if (context.deadline.expired()) break;
    ++checked;
    Pose2 placed = rm.node(static_cast<roadmap::NodeId>(i)).compose(grasp->object_in_robot);
    if (request->reversed()) placed.yaw = geometry::normalizeAngle(placed.yaw + M_PI);
    if (!world->collision->isValid(object_body, placed, *others, false)) continue;
    bool inside = object->placement_regions.empty();
    for (const auto& name : object->placement_regions) {
      const auto* region = world->scene.region(name);
      inside = inside || (region != nullptr && footprintInside(*object, placed, *region));
    }
    if (!inside) continue;
    reply.nodes().push_back(static_cast<std::int32_t>(i));
    reply.object_poses().push_back(toWire(placed));
  }
  reply.nodes_checked(checked);
  return encodeMessage(reply);
}

StatusOr<Bytes> RoadmapWorkerApp::handleStatus(const RequestContext& /*context*/, const Bytes& payload) {
  auto request = decodeMessage<wire::StatusRequest>(payload, "status");
  if (!request.isOk()) return request.status();
  wire::StatusReply reply;
  reply.protocol_version(transport::protocolVersion());
  reply.grow_requests(grow_requests_.load());
  reply.grow_reused(grow_reused_.load());
  reply.grow_loaded(grow_loaded_.load());
  reply.validations(validations_.load());
  {
    std::lock_guard<std::mutex> lock(states_mutex_);
    reply.stored_states(static_cast<std::uint32_t>(states_.size()));
  }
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
  {
    // The distributed roadmaps ("grow"), at their latest state.
    std::lock_guard<std::mutex> lock(world->roadmaps_mutex);
    for (const auto& [hash, rm] : world->live) {
      wire::RoadmapStatus s;
      s.body(world->collision->bodyName(rm->body()));
      s.type(roadmap::roadmapTypeName(rm->type()));
      s.num_nodes(static_cast<std::uint32_t>(rm->numNodes()));
      s.num_edges(static_cast<std::uint32_t>(rm->numEdges()));
      s.memory_bytes(rm->memoryBytes());
      reply.roadmaps().push_back(s);
    }
  }
  return encodeMessage(reply);
}

}  // namespace asymov::roadmap_worker
