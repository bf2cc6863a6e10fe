// libFuzzer harness: every wire message a process decodes. The first byte picks the receiver, the
// rest is the payload it gets:
//   - a roadmap worker's handlers (load_scene, extend, grow, path, validate_path, grasp_set,
//     placement_set, status) on a fresh worker that has loaded problems/b1's scene;
//   - a task worker's handlers (load, evaluate, applicable, successor, goal, unload) on a fresh worker
//     that has loaded problems/b1's domain and problem as "b1";
//   - a roadmap snapshot from a grow reply (the persistence format) against b1's world;
//   - the replies a client decodes (roadmap, task and plan service) and the coordinator's plan request
//     up to the files it would write;
//   - the DDS receive path of every topic type (GuardedType over the generated PubSubTypes: RPC
//     envelopes, presence, the ROS 2 plan request).
// Handlers run under a 5 ms deadline. With ASYMOV_FUZZ_SEED_DIR set, start-up writes one well-formed
// input per receiver there (deploy/fuzz.sh seeds the corpus with it).
#include <asymov/idl/envelopePubSubTypes.h>
#include <asymov/idl/plan_servicePubSubTypes.h>
#include <asymov/idl/presencePubSubTypes.h>
#include <asymov/idl/roadmapPubSubTypes.h>
#include <asymov/idl/taskPubSubTypes.h>
#include <asymov_msgs/msg/PlanRequestPubSubTypes.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "asymov/core/diagnostics.h"
#include "asymov/geometry/collision_world.h"
#include "asymov/geometry/scene_files.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/roadmap_rpc/roadmap_codec.h"
#include "asymov/roadmap_rpc/scene_files_wire.h"
#include "asymov/transport/guarded_type.h"
#include "roadmap_worker_app.h"
#include "task_worker_app.h"

namespace {

namespace wire = asymov::roadmap_rpc;
namespace task = asymov::task;
using asymov::transport::Bytes;
using asymov::transport::decodeMessage;
using asymov::transport::encodeMessage;
using asymov::transport::protocolVersion;
using asymov::transport::RequestContext;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kProblems = ASYMOV_PROBLEMS_DIR;

// Fuzzed requests get 5 ms (a handler must honour it: libFuzzer's -timeout catches one that does not);
// the set-up loads of b1 get 60 s.
RequestContext context(std::chrono::milliseconds budget = std::chrono::milliseconds(5)) {
  RequestContext c;
  c.deadline = asymov::Deadline::in(budget);
  return c;
}
constexpr std::chrono::milliseconds kSetUp{60000};

Bytes loadSceneRequest() {
  wire::LoadSceneRequest r;
  r.protocol_version(protocolVersion());
  r.file_name(kProblems + "/b1/scene.yaml");
  r.yaml_text(readFile(kProblems + "/b1/scene.yaml"));
  return encodeMessage(r);
}

Bytes taskLoadRequest() {
  task::LoadRequest r;
  r.protocol_version(protocolVersion());
  r.problem_id("b1");
  r.domain_text(readFile(kProblems + "/b1/domain.pddl"));
  r.problem_text(readFile(kProblems + "/b1/problem.pddl"));
  return encodeMessage(r);
}

// Workers with b1 loaded are kept for kReuse inputs, then made afresh (bounded state; loading a scene
// for every input would cost most of the time).
constexpr int kReuse = 16;

asymov::roadmap_worker::RoadmapWorkerApp& roadmapWorker() {
  static const Bytes load = loadSceneRequest();
  static std::unique_ptr<asymov::roadmap_worker::RoadmapWorkerApp> app;
  static int uses = 0;
  if (!app || ++uses % kReuse == 0) {
    app = std::make_unique<asymov::roadmap_worker::RoadmapWorkerApp>();
    if (!app->handleLoadScene(context(kSetUp), load).isOk()) std::abort();  // the shipped scene must load
  }
  return *app;
}

asymov::task_worker::TaskWorkerApp& taskWorker() {
  static const Bytes load = taskLoadRequest();
  static std::unique_ptr<asymov::task_worker::TaskWorkerApp> app;
  static int uses = 0;
  if (!app || ++uses % kReuse == 0) {
    app = std::make_unique<asymov::task_worker::TaskWorkerApp>(asymov::task_worker::TaskWorkerOptions{});
    if (!app->handleLoad(context(kSetUp), load).isOk()) std::abort();
  }
  return *app;
}

struct B1 {
  asymov::geometry::Scene scene;
  std::shared_ptr<const asymov::geometry::CollisionWorld> world;
  asymov::roadmap::RoadmapSettings settings(std::uint64_t seed) const {
    return asymov::roadmap_worker::settingsFor(scene.robots.front(), seed);
  }
};

const B1& b1() {
  static const B1 b1 = [] {
    asymov::Diagnostics diagnostics;
    auto scene = asymov::geometry::loadScene(kProblems + "/b1/scene.yaml", diagnostics);
    if (!scene.isOk()) std::abort();
    auto created = asymov::geometry::CollisionWorld::create(*scene);
    if (!created.isOk()) std::abort();
    return B1{*scene, *created};
  }();
  return b1;
}

template <typename T>
void decodeAs(const Bytes& payload) {
  (void)decodeMessage<T>(payload, "fuzz").isOk();
}

// The DDS receive path of one topic type: what a DataReader does with a sample's bytes.
template <typename PubSubT>
void receiveAs(const Bytes& payload) {
  asymov::transport::GuardedType<PubSubT> type;
  eprosima::fastrtps::rtps::SerializedPayload_t sample(static_cast<std::uint32_t>(payload.size()));
  if (!payload.empty()) std::copy(payload.begin(), payload.end(), sample.data);
  sample.length = static_cast<std::uint32_t>(payload.size());
  void* data = type.createData();
  (void)type.deserialize(&sample, data);
  type.deleteData(data);
}

void clientReplies(const Bytes& payload) {
  decodeAs<wire::LoadSceneReply>(payload);
  decodeAs<wire::ExtendReply>(payload);
  decodeAs<wire::GrowReply>(payload);
  decodeAs<wire::PathReply>(payload);
  decodeAs<wire::ValidatePathReply>(payload);
  decodeAs<wire::GraspSetReply>(payload);
  decodeAs<wire::PlacementSetReply>(payload);
  decodeAs<wire::StatusReply>(payload);
  decodeAs<task::LoadReply>(payload);
  decodeAs<task::EvaluateReply>(payload);
  decodeAs<task::ApplicableReply>(payload);
  decodeAs<task::SuccessorReply>(payload);
  decodeAs<task::GoalReply>(payload);
  decodeAs<task::UnloadReply>(payload);
  decodeAs<asymov::plan_service::PlanProgress>(payload);
  decodeAs<asymov::plan_service::PlanResult>(payload);
}

// The coordinator's plan request, up to the files it would write.
void planRequest(const Bytes& payload) {
  auto request = decodeMessage<asymov::plan_service::PlanRequest>(payload, "plan request");
  if (!request.isOk()) return;
  for (const auto& file : asymov::roadmap_rpc::sceneFilesFromWire(request->scene_files()))
    (void)asymov::geometry::checkSceneFileName(file.name).isOk();
}

void snapshot(const Bytes& payload) {
  const auto& world = b1().world;
  (void)asymov::roadmap_rpc::roadmapFromSnapshot(payload, world,
                                                 asymov::roadmap_worker::findBody(*world, "f1"),
                                                 asymov::roadmap::RoadmapType::kTransit, b1().settings(5))
      .isOk();
}

void topics(const Bytes& payload) {
  receiveAs<asymov::envelope::RequestPubSubType>(payload);
  receiveAs<asymov::envelope::RequestBatchPubSubType>(payload);
  receiveAs<asymov::envelope::ReplyPubSubType>(payload);
  receiveAs<asymov::envelope::ReplyBatchPubSubType>(payload);
  receiveAs<asymov::envelope::CancelRequestPubSubType>(payload);
  receiveAs<asymov::presence::WorkerAnnouncementPubSubType>(payload);
  receiveAs<asymov_msgs::msg::PlanRequestPubSubType>(payload);
}

using Receiver = std::function<void(const Bytes&)>;
using RoadmapHandler = asymov::StatusOr<Bytes> (asymov::roadmap_worker::RoadmapWorkerApp::*)(
    const RequestContext&, const Bytes&);
using TaskHandler = asymov::StatusOr<Bytes> (asymov::task_worker::TaskWorkerApp::*)(const RequestContext&,
                                                                                    const Bytes&);

Receiver roadmap(RoadmapHandler handler) {
  return [handler](const Bytes& payload) { (void)(roadmapWorker().*handler)(context(), payload).isOk(); };
}
Receiver taskHandler(TaskHandler handler) {
  return [handler](const Bytes& payload) { (void)(taskWorker().*handler)(context(), payload).isOk(); };
}
// load_scene, load and unload change what a worker holds: each input gets a fresh worker.
void loadScene(const Bytes& payload) {
  asymov::roadmap_worker::RoadmapWorkerApp app;
  (void)app.handleLoadScene(context(), payload).isOk();
}
void taskLoad(const Bytes& payload) {
  asymov::task_worker::TaskWorkerApp app{asymov::task_worker::TaskWorkerOptions{}};
  (void)app.handleLoad(context(), payload).isOk();
}
void taskUnload(const Bytes& payload) {
  asymov::task_worker::TaskWorkerApp app{asymov::task_worker::TaskWorkerOptions{}};
  task::LoadRequest load;
  load.protocol_version(protocolVersion());
  load.problem_id("b1");
  load.domain_text(
      "(define (domain d) (:requirements :strips) (:predicates (p) (q))"
      " (:action a :parameters () :precondition (q) :effect (p)))");
  load.problem_text("(define (problem b1) (:domain d) (:init (q)) (:goal (p)))");
  if (!app.handleLoad(context(kSetUp), encodeMessage(load)).isOk()) std::abort();
  (void)app.handleUnload(context(), payload).isOk();
}

struct Target {
  const char* name;
  Receiver receive;
  Bytes seed;  // one well-formed payload
};

std::vector<Target> makeTargets() {
  using App = asymov::roadmap_worker::RoadmapWorkerApp;
  using TaskApp = asymov::task_worker::TaskWorkerApp;
  const auto v = protocolVersion();
  std::vector<Target> t;
  t.push_back({"load_scene", loadScene, loadSceneRequest()});
  {
    wire::ExtendRequest r;
    r.protocol_version(v);
    r.robot("f1");
    r.n_nodes(20);
    r.seed(3);
    t.push_back({"extend", roadmap(&App::handleExtend), encodeMessage(r)});
  }
  {
    wire::GrowRequest r;
    r.protocol_version(v);
    r.body("f1");
    r.settings(wire::settingsToWire(b1().settings(5)));
    r.n_nodes(20);
    t.push_back({"grow", roadmap(&App::handleGrow), encodeMessage(r)});
  }
  {
    wire::PathRequest r;
    r.protocol_version(v);
    r.robot("f1");
    r.start(wire::poseToWire({1, 1, 0}));
    r.targets({wire::poseToWire({3, 2, 1.5})});
    t.push_back({"path", roadmap(&App::handlePath), encodeMessage(r)});
  }
  {
    wire::ValidatePathRequest r;
    r.protocol_version(v);
    r.body("f1");
    r.waypoints({wire::poseToWire({1, 1, 0}), wire::poseToWire({2, 1, 0})});
    t.push_back({"validate_path", roadmap(&App::handleValidatePath), encodeMessage(r)});
  }
  {
    wire::GraspSetRequest r;
    r.protocol_version(v);
    r.robot("f1");
    r.object("bb");
    r.object_pose(wire::poseToWire({4, 4, 0}));
    t.push_back({"grasp_set", roadmap(&App::handleGraspSet), encodeMessage(r)});
  }
  {
    wire::PlacementSetRequest r;
    r.protocol_version(v);
    r.robot("f1");
    r.object("bb");
    r.max_nodes(10);
    t.push_back({"placement_set", roadmap(&App::handlePlacementSet), encodeMessage(r)});
  }
  {
    wire::StatusRequest r;
    r.protocol_version(v);
    t.push_back({"status", roadmap(&App::handleStatus), encodeMessage(r)});
  }
  // The task worker's requests work on b1's initial state.
  asymov::task_worker::TaskWorkerApp app{asymov::task_worker::TaskWorkerOptions{}};
  auto loaded =
      decodeMessage<task::LoadReply>(*app.handleLoad(context(kSetUp), taskLoadRequest()), "load reply");
  if (!loaded.isOk()) std::abort();
  t.push_back({"task_load", taskLoad, taskLoadRequest()});
  {
    task::EvaluateRequest r;
    r.protocol_version(v);
    r.problem_id("b1");
    r.heuristic("ff");
    r.num_states(1);
    r.state_words(loaded->initial_state());
    r.fact_costs_of({0, 1});
    t.push_back({"evaluate", taskHandler(&TaskApp::handleEvaluate), encodeMessage(r)});
  }
  task::StateRequest state;
  state.protocol_version(v);
  state.problem_id("b1");
  state.state(loaded->initial_state());
  t.push_back({"applicable", taskHandler(&TaskApp::handleApplicable), encodeMessage(state)});
  state.action(0);
  t.push_back({"successor", taskHandler(&TaskApp::handleSuccessor), encodeMessage(state)});
  t.push_back({"goal", taskHandler(&TaskApp::handleGoal), encodeMessage(state)});
  {
    task::UnloadRequest r;
    r.protocol_version(v);
    r.problem_id("b1");
    t.push_back({"unload", taskUnload, encodeMessage(r)});
  }
  {
    wire::GrowRequest r;
    r.protocol_version(v);
    r.body("f1");
    r.settings(wire::settingsToWire(b1().settings(5)));
    r.n_nodes(15);
    auto reply = decodeMessage<wire::GrowReply>(
        *roadmapWorker().handleGrow(context(kSetUp), encodeMessage(r)), "grow");
    if (!reply.isOk()) std::abort();
    t.push_back({"snapshot", snapshot, reply->snapshot()});
  }
  {
    wire::GraspSetReply r;
    r.protocol_version(v);
    r.nodes({1, 2});
    r.robot_poses({wire::poseToWire({1, 2, 3}), wire::poseToWire({4, 5, 6})});
    r.reversed({false, true});
    t.push_back({"client_replies", clientReplies, encodeMessage(r)});
  }
  {
    asymov::plan_service::PlanRequest r;
    r.protocol_version(v);
    r.request_id("fuzz-1");
    r.scene().name("scene.yaml");
    r.scene().text(readFile(kProblems + "/b1/scene.yaml"));
    asymov::common::SceneFile file;
    file.name("meshes/box.stl");
    file.bytes({1, 2, 3});
    r.scene_files({file});
    r.time_limit(10);
    r.initial_nodes(100);
    t.push_back({"plan_request", planRequest, encodeMessage(r)});
  }
  {
    asymov::envelope::Request r;
    r.method("grow");
    r.payload(Bytes{1, 2, 3, 4});
    asymov::envelope::RequestPubSubType type;
    eprosima::fastrtps::rtps::SerializedPayload_t sample(type.getSerializedSizeProvider(&r)());
    type.serialize(&r, &sample);
    t.push_back({"topics", topics, Bytes(sample.data, sample.data + sample.length)});
  }
  return t;
}

const std::vector<Target>& targets() {
  static const std::vector<Target> all = makeTargets();
  return all;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const auto& all = targets();
  if (const char* dir = std::getenv("ASYMOV_FUZZ_SEED_DIR")) {
    for (std::size_t i = 0; i < all.size(); ++i) {
      std::ofstream out(std::string(dir) + "/" + all[i].name, std::ios::binary | std::ios::trunc);
      out.put(static_cast<char>(i));
      out.write(reinterpret_cast<const char*>(all[i].seed.data()),
                static_cast<std::streamsize>(all[i].seed.size()));
    }
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto& all = targets();
  const Bytes payload(data + 1, data + size);
  all[data[0] % all.size()].receive(payload);
  return 0;
}
