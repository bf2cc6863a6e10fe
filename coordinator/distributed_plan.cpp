// `asymov plan --distributed`: finds a coordinator through presence (role "coordinator"), sends the
// files' contents as a PlanRequest, prints the progress samples of its request, and handles the
// result exactly like the embedded mode (same plan.json / SVG / output / exit codes). Exit 40 with a
// clear message when no coordinator answers in time or the coordinator is lost mid-request.
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

#include "asymov/core/exit_codes.h"
#include "asymov/geometry/scene_files.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/plan/plan_json.h"
#include "asymov/plan/plan_validator.h"
#include "asymov/roadmap_rpc/scene_files_wire.h"
#include "asymov/transport/cdr_codec.h"
#include "asymov/transport/presence.h"
#include "asymov/transport/rpc_client.h"
#include "asymov/transport/security.h"
#include "asymov/transport/subscriber.h"
#include "coordinator_service.h"
#include "planner_app.h"

namespace asymov::coordinator {

namespace {

namespace fs = std::filesystem;

// How often a request is sent again to a coordinator lost during it that answers again.
constexpr int kPlanResends = 2;
// A coordinator acknowledges a plan request as it arrives (before it queues behind another client's):
// a request lost in a mutual re-discovery (both sides paused or cut off past the participant lease)
// is sent again after this instead of waiting out the whole reply deadline.
constexpr std::chrono::seconds kPlanAckTimeout{10};

int unavailableError(const std::string& message) {
  std::cerr << "error: " << message << "\n";
  return kExitUnavailable;
}

// Joining DDS or creating an endpoint failed: exit 30 when the configuration is at fault (an
// enclave DDS Security refused, permissions that do not grant the topic), else 40.
int joinError(const std::string& what, const Status& status) {
  std::cerr << "error: " << what << status.toString() << "\n";
  return transport::joinFailureExitCode(status);
}

StatusOr<plan_service::InputFile> readInput(const std::string& path) {
  std::ifstream in(path);
  if (!in) return notFound("cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  plan_service::InputFile file;
  file.name(std::filesystem::path(path).filename().string());
  file.text(text.str());
  return file;
}

std::string absolute(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

// SIGINT/SIGTERM while the client is a DDS participant: the request is cancelled (the coordinator is
// told) and the client leaves DDS cleanly. Killed by the default action instead, it left its
// shared-memory port to the coordinator marked inoperative, and every later client that took the
// same port number found no coordinator (exit 40).
class InterruptWatch {
 public:
  InterruptWatch() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGINT);
    sigaddset(&set_, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set_, &previous_);  // inherited by the DDS threads created next
    thread_ = std::thread([this] {
      const timespec tick{0, 50'000'000};
      while (!stop_) {
        if (int sig = sigtimedwait(&set_, nullptr, &tick); sig > 0) {
          signal_ = sig;
          token_.cancel();
          std::fprintf(stderr, "; signal %d: cancelling the request\n", sig);
        }
      }
    });
  }
  ~InterruptWatch() {
    stop_ = true;
    thread_.join();
    pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }
  InterruptWatch(const InterruptWatch&) = delete;
  InterruptWatch& operator=(const InterruptWatch&) = delete;
  const CancelToken& token() const { return token_; }
  bool interrupted() const { return signal_ != 0; }

 private:
  sigset_t set_, previous_;
  CancelToken token_;
  std::atomic<int> signal_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

int interruptedExit() {
  std::cerr << "interrupted: the request was cancelled\n";
  return kExitInterrupted;
}

}  // namespace

int runPlanDistributed(const PlanCommandOptions& o) {
  auto transport_options = transport::resolveTransportOptions(o.transport);
  if (!transport_options.isOk()) {
    std::cerr << "error: " << transport_options.status().toString() << "\n";
    return kExitInputError;
  }
  plan_service::PlanRequest request;
  request.protocol_version(transport::protocolVersion());
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  // This process's requests: "<host>-<pid>-<n>" (n > 1 after a re-send).
  const std::string ours = std::string(host) + "-" + std::to_string(::getpid()) + "-";
  request.request_id(ours + "1");
  auto scene = readInput(o.scene);
  auto domain = readInput(o.domain);
  auto problem = readInput(o.problem);
  for (const auto* f : {&scene, &domain, &problem}) {
    if (!f->isOk()) {
      std::cerr << "error: " << f->status().message() << "\n";
      return kExitInputError;
    }
  }
  request.scene(*scene);
  {
    // The files the scene reads (meshes, OctoMaps, URDFs) go with it: the coordinator and its workers
    // may run on other hosts. A scene that does not load here is sent as it is (the coordinator's
    // diagnostics name what is wrong).
    Diagnostics ignored;
    if (auto loaded = geometry::loadScene(o.scene, ignored); loaded.isOk()) {
      auto files = geometry::sceneFilesOf(*loaded);
      if (!files.isOk()) {
        std::cerr << "error: " << files.status().message() << "\n";
        return kExitInputError;
      }
      request.scene_files(roadmap_rpc::sceneFilesToWire(*files));
    }
  }
  request.domain(*domain);
  request.problem(*problem);
  request.seed(o.seed);
  request.time_limit(o.time_limit);
  request.initial_nodes(o.initial_nodes);
  request.back_propagation(!o.no_backprop);
  request.learning(!o.no_learning);
  request.least_commitment(!o.no_lazy);
  request.blocker_hint(!o.no_blocker_hint);
  request.distance_tiebreak(!o.no_distance_tiebreak);
  request.blocker_subgoals(!o.no_blocker_subgoals);
  request.helpful_actions(!o.no_helpful_actions);
  request.shared_roadmaps(!o.no_shared_roadmaps);
  request.improve(o.improve);
  request.portfolio(!o.no_portfolio);

  const InterruptWatch interrupt;
  auto participant =
      transport::ParticipantFactory::create(*transport_options, "asymov-plan-" + request.request_id());
  if (!participant.isOk()) return joinError("cannot join DDS: ", participant.status());
  auto monitor = transport::PresenceMonitor::create(*participant);
  if (!monitor.isOk()) return joinError("", monitor.status());
  const Deadline find_deadline = Deadline::in(std::chrono::duration<double>(o.wait_coordinator));
  std::string coordinator = o.coordinator_id;
  while (coordinator.empty() || !(*monitor)->worker(coordinator)) {
    if (coordinator.empty()) {
      for (const auto& w : (*monitor)->liveWorkers()) {
        if (w.role == kCoordinatorRole) {
          coordinator = w.worker_id;
          break;
        }
      }
      if (!coordinator.empty()) break;
    }
    if (interrupt.interrupted()) return interruptedExit();
    if (find_deadline.expired()) {
      return unavailableError("no asymov coordinator" +
                              (o.coordinator_id.empty() ? "" : " '" + o.coordinator_id + "'") +
                              " answered within " + std::to_string(o.wait_coordinator) + " s on DDS domain " +
                              std::to_string(transport_options->domain_id) + " (transport " +
                              std::string(transport::transportModeName(transport_options->mode)) +
                              "); start asymov-coordinator, or plan without --distributed");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  transport::RpcClientOptions client_options;
  client_options.server_id = coordinator;
  client_options.flush_delay = std::chrono::microseconds(0);
  client_options.ack_timeout = kPlanAckTimeout;
  auto client = transport::RpcClient::create(*participant, client_options);
  if (!client.isOk()) return joinError("", client.status());
  if (Status st = (*client)->waitForServer(find_deadline.within(std::chrono::seconds(5))); !st.isOk()) {
    return unavailableError("coordinator " + coordinator + " does not answer: " + st.toString());
  }
  // Progress of this request only.
  std::atomic<bool> quiet{o.quiet};
  transport::Subscriber<plan_service::PlanProgressPubSubType>::Callbacks callbacks;
  callbacks.on_sample = [&quiet, ours](plan_service::PlanProgress&& s, const transport::fdds::SampleInfo&) {
    if (quiet || s.request_id().rfind(ours, 0) != 0) return;
    std::fprintf(
        stderr,
        "[%6.2fs] expanded %llu  frontier %u  roadmap nodes %llu  best h %.1f  back-propagations %llu  "
        "learning %llu\n",
        s.seconds(), static_cast<unsigned long long>(s.expansions()), s.frontier(),
        static_cast<unsigned long long>(s.roadmap_nodes()), s.best_h(),
        static_cast<unsigned long long>(s.back_propagations()),
        static_cast<unsigned long long>(s.learning_actions()));
  };
  auto progress = transport::Subscriber<plan_service::PlanProgressPubSubType>::create(
      *participant, kPlanProgressTopic, transport::kRpcReaderProfile, callbacks);
  if (!progress.isOk()) return joinError("", progress.status());
  if (!o.quiet) std::fprintf(stderr, "; sent to coordinator %s\n", coordinator.c_str());

  // Generous: the search's limit plus extraction, validation and the wait for workers.
  const Deadline reply_deadline =
      Deadline::in(std::chrono::duration<double>(2 * o.time_limit + 120), interrupt.token());
  auto reply = (*client)->call(kPlanMethod, transport::encodeMessage(request), reply_deadline).get();
  // A coordinator lost mid-request (paused past its lease, or restarted by its supervisor under the
  // same id) has dropped the request: when it answers again within --wait-coordinator, the request
  // is sent again under a new id (the plan is the same: same inputs and seed).
  for (int resend = 1; resend <= kPlanResends && reply.status.code() == StatusCode::kUnavailable; ++resend) {
    std::fprintf(stderr,
                 "; coordinator %s lost during the request (%s); waiting up to %g s for it, then sending "
                 "the request again (%d/%d)\n",
                 coordinator.c_str(), reply.status.message().c_str(), o.wait_coordinator, resend,
                 kPlanResends);
    const Deadline back = Deadline::in(std::chrono::duration<double>(o.wait_coordinator));
    if (!(*client)->waitForServer(back).isOk()) break;
    request.request_id(ours + std::to_string(resend + 1));
    reply = (*client)->call(kPlanMethod, transport::encodeMessage(request), reply_deadline).get();
  }
  progress->reset();
  if (interrupt.interrupted()) return interruptedExit();
  if (!reply.status.isOk()) {
    if (reply.status.code() == StatusCode::kUnavailable) {
      return unavailableError(
          "coordinator " + coordinator +
          " was lost during the request (it died or restarted): " + reply.status.message());
    }
    return unavailableError("coordinator " + coordinator + " gave no result: " + reply.status.toString());
  }
  auto result = transport::decodeMessage<plan_service::PlanResult>(reply.payload, "plan result");
  if (!result.isOk())
    return unavailableError("coordinator " + coordinator + ": " + result.status().toString());
  hybrid::PlanningResult planning;
  planning.exit_code = result->exit_code();
  planning.status = Status(static_cast<StatusCode>(result->status_code()), result->status_text());
  planning.diagnostics = result->diagnostics();
  planning.schedule_warning = result->schedule_warning();
  planning.sequential_duration = result->sequential_duration();
  if (planning.exit_code == kExitUnavailable) return unavailableError(planning.status.message());
  if (!result->plan_json().empty()) {
    nlohmann::json doc = nlohmann::json::parse(result->plan_json(), nullptr, false);
    Diagnostics diagnostics;
    auto plan = doc.is_discarded() ? StatusOr<plan::PlanFile>(invalidArgument("not JSON"))
                                   : plan::planFromJson(doc, "plan from " + coordinator, diagnostics);
    if (!plan.isOk()) {
      std::cerr << "internal error: the coordinator's plan cannot be read: " << plan.status().toString()
                << "\n"
                << diagnostics.toString();
      return kExitInternalError;
    }
    // The inputs as this client knows them (the coordinator planned from temporary copies): the
    // files the scene reads were beside the coordinator's copy, they are beside this client's scene.
    const fs::path their_folder = fs::path(plan->scene_file).parent_path();
    const fs::path our_folder = fs::path(absolute(o.scene)).parent_path();
    auto mine = [&](std::vector<geometry::Shape>& shapes) {
      for (auto& s : shapes) {
        if (s.file.empty()) continue;
        const std::string name = geometry::nameInFolder(s.file, their_folder);
        if (!name.empty()) s.file = (our_folder / name).lexically_normal().string();
      }
    };
    for (auto& obstacle : plan->obstacles) mine(obstacle.shapes);
    for (auto& body : plan->bodies) mine(body.shapes);
    plan->scene_file = absolute(o.scene);
    plan->domain_file = absolute(o.domain);
    plan->problem_file = absolute(o.problem);
    // The coordinator validated the plan; this client checks it again against its own files before
    // it writes anything (a plan from the wire is not trusted).
    const plan::ValidationReport report = plan::validatePlan(*plan);
    if (!report.valid) {
      std::cerr << "internal error: the plan of coordinator " << coordinator
                << " fails this client's validation:\n"
                << report.toString() << "\n";
      return kExitInternalError;
    }
    plan->statistics["client_validation"] = {
        {"valid", true}, {"samples_checked", report.samples_checked}, {"pair_checks", report.pair_checks}};
    planning.plan = std::move(*plan);
  }
  return reportPlanningResult(o, planning);
}

}  // namespace asymov::coordinator
