// CoordinatorService: request -> temporary input files -> runPlanningPipeline (distributed roadmaps)
// -> PlanResult; progress samples while planning; shutdown semantics.
#include "coordinator_service.h"

#include <malloc.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "asymov/core/exit_codes.h"
#include "asymov/geometry/scene_files.h"
#include "asymov/hybrid/planning_pipeline.h"
#include "asymov/plan/plan_json.h"
#include "asymov/roadmap_rpc/distributed_backend.h"
#include "asymov/roadmap_rpc/scene_files_wire.h"
#include "asymov/transport/cdr_codec.h"
#include "remote_heuristic.h"

namespace asymov::coordinator {

namespace fs = std::filesystem;

Status checkInputFileName(const std::string& name, const char* what) {
  if (name.empty()) return invalidArgument(std::string(what) + ": empty file name");
  if (name == "." || name == ".." || name.find('/') != std::string::npos ||
      name.find('\0') != std::string::npos)
    return invalidArgument(std::string(what) + ": file name '" + name +
                           "' must be a plain name without folders");
  return Status::ok();
}

namespace {

plan_service::PlanResult resultOf(const std::string& request_id, int exit_code, const Status& status) {
  plan_service::PlanResult r;
  r.protocol_version(transport::protocolVersion());
  r.request_id(request_id);
  r.exit_code(exit_code);
  r.status_code(static_cast<std::int32_t>(status.code()));
  r.status_text(status.message());
  r.sequential_duration(0);
  return r;
}

// A private folder removed on destruction.
struct TempDir {
  fs::path path;
  ~TempDir() {
    std::error_code ignored;
    if (!path.empty()) fs::remove_all(path, ignored);
  }
};

// Request folders of coordinators that were killed (SIGKILL leaves them): "asymov-coordinator-<pid>-<n>"
// whose process is gone.
void removeStaleRequestFolders(const fs::path& base) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(base, error)) {
    const std::string name = entry.path().filename().string();
    const std::string prefix = "asymov-coordinator-";
    if (name.rfind(prefix, 0) != 0 || !entry.is_directory(error)) continue;
    const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
    if (pid <= 0 || pid == ::getpid() || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)) {
      if (pid != ::getpid()) fs::remove_all(entry.path(), error);
    }
  }
}

}  // namespace

StatusOr<std::unique_ptr<CoordinatorService>> CoordinatorService::create(
    std::shared_ptr<transport::Participant> participant, CoordinatorOptions options) {
  std::unique_ptr<CoordinatorService> self(new CoordinatorService());
  self->options_ = options;
  self->participant_ = participant;
  removeStaleRequestFolders(options.work_dir.empty() ? fs::temp_directory_path()
                                                     : fs::path(options.work_dir));
  if (!options.embedded_roadmaps) {
    roadmap_rpc::WorkerPoolOptions pool_options;
    pool_options.attempt_timeout = options.worker_timeout;
    auto pool = roadmap_rpc::WorkerPool::create(participant, pool_options);
    if (!pool.isOk()) return pool.status();
    self->pool_ = *pool;
  }
  if (!options.task_worker.empty()) {
    // Made once: the task workers are discovered while the coordinator waits for requests.
    auto presence = transport::PresenceMonitor::create(participant);
    if (!presence.isOk()) return presence.status();
    self->task_presence_ = std::move(*presence);
  }
  auto progress = transport::Publisher<plan_service::PlanProgressPubSubType>::create(
      participant, kPlanProgressTopic, transport::kRpcWriterProfile);
  if (!progress.isOk()) return progress.status();
  self->progress_ = std::move(*progress);
  transport::RpcServerOptions server_options;
  server_options.server_id = options.id;
  server_options.worker_threads = 1;  // one plan at a time; the others queue
  server_options.role = kCoordinatorRole;
  auto server = transport::RpcServer::create(participant, server_options);
  if (!server.isOk()) return server.status();
  CoordinatorService* raw = self.get();
  (*server)->registerHandler(
      kPlanMethod, [raw](const transport::RequestContext& context, const transport::Bytes& payload) {
        return raw->handlePlan(context, payload);
      });
  self->server_ = std::move(*server);
  return self;
}

CoordinatorService::~CoordinatorService() {
  shutdown();
  server_.reset();  // waits for the running handler
  pool_.reset();
}

void CoordinatorService::shutdown() {
  shutting_down_ = true;
  std::lock_guard<std::mutex> lock(running_mutex_);
  running_.cancel();
}

StatusOr<transport::Bytes> CoordinatorService::handlePlan(const transport::RequestContext& context,
                                                          const transport::Bytes& payload) {
  auto request = transport::decodeMessage<plan_service::PlanRequest>(payload, "plan request");
  if (!request.isOk()) return request.status();
  // The client's cancel (or its deadline) and shutdown() both cancel the search.
  return transport::encodeMessage(plan(*request, context.deadline.token()));
}

void CoordinatorService::setObserver(Observer observer) {
  std::lock_guard<std::mutex> lock(observer_mutex_);
  observer_ = std::move(observer);
}

plan_service::PlanResult CoordinatorService::plan(const plan_service::PlanRequest& request,
                                                  const CancelToken& cancel,
                                                  const hybrid::ProgressFn& extra_progress) {
  std::lock_guard<std::mutex> one_at_a_time(plan_mutex_);
  {
    std::lock_guard<std::mutex> lock(running_mutex_);
    running_ = cancel;  // shutdown() cancels it
  }
  auto result = planOne(request, cancel, extra_progress);
  {
    std::lock_guard<std::mutex> lock(running_mutex_);
    running_ = CancelToken();
  }
  // A request's search, roadmaps and validation are freed by now: give the freed pages back to the
  // system (glibc keeps them in its per-thread arenas otherwise, and a long-running coordinator's
  // RSS then climbs with every request thread and worker fault although its heap does not).
  ::malloc_trim(0);
  Observer observer;
  {
    std::lock_guard<std::mutex> lock(observer_mutex_);
    observer = observer_;
  }
  if (observer) observer(request, result);
  return result;
}

plan_service::PlanResult CoordinatorService::planOne(const plan_service::PlanRequest& request,
                                                     const CancelToken& cancel,
                                                     const hybrid::ProgressFn& extra_progress) {
  const std::string& id = request.request_id();
  if (shutting_down_) {
    return resultOf(id, kExitUnavailable, unavailable("coordinator " + options_.id + " is shutting down"));
  }
  spdlog::info("coordinator {}: request {} ({}, {}, {}; seed {})", options_.id, id, request.scene().name(),
               request.domain().name(), request.problem().name(), request.seed());
  for (auto [file, what] : {std::pair{&request.scene(), "scene"}, std::pair{&request.domain(), "domain"},
                            std::pair{&request.problem(), "problem"}}) {
    if (Status st = checkInputFileName(file->name(), what); !st.isOk())
      return resultOf(id, kExitInputError, st);
  }
  if (!(request.time_limit() > 0) || request.initial_nodes() < 1) {
    return resultOf(id, kExitInputError, invalidArgument("time_limit must be > 0 and initial_nodes >= 1"));
  }
  // The files, under the names the client gave (diagnostics name them), in a private folder.
  TempDir dir;
  const fs::path base = options_.work_dir.empty() ? fs::temp_directory_path() : fs::path(options_.work_dir);
  dir.path =
      base / ("asymov-coordinator-" + std::to_string(::getpid()) + "-" + std::to_string(request_counter_++));
  std::error_code error;
  fs::create_directories(dir.path / "scene", error);
  fs::create_directories(dir.path / "domain", error);
  fs::create_directories(dir.path / "problem", error);
  auto write = [&](const plan_service::InputFile& file, const char* sub) -> StatusOr<std::string> {
    const fs::path path = dir.path / sub / file.name();
    std::ofstream out(path);
    out << file.text();
    if (!out) return unavailable("coordinator: cannot write " + path.string());
    return path.string();
  };
  // The files the scene reads, beside it under their relative names.
  if (Status st = geometry::writeSceneFiles(dir.path / "scene",
                                            roadmap_rpc::sceneFilesFromWire(request.scene_files()));
      !st.isOk()) {
    return resultOf(id, st.code() == StatusCode::kInvalidArgument ? kExitInputError : kExitInternalError,
                    Status(st.code(), request.scene().name() + ": " + st.message()));
  }
  auto scene_path = write(request.scene(), "scene");
  auto domain_path = write(request.domain(), "domain");
  auto problem_path = write(request.problem(), "problem");
  for (const auto* p : {&scene_path, &domain_path, &problem_path}) {
    if (!p->isOk()) return resultOf(id, kExitInternalError, p->status());
  }

  hybrid::PlanningRequest planning;
  planning.scene_file = *scene_path;
  planning.domain_file = *domain_path;
  planning.problem_file = *problem_path;
  planning.time_limit = request.time_limit();
  planning.world.seed = request.seed();
  planning.world.initial_nodes = request.initial_nodes();
  planning.search.back_propagation = request.back_propagation();
  planning.search.learning = request.learning();
  planning.search.least_commitment = request.least_commitment();
  planning.search.blocker_hint = request.blocker_hint();
  planning.search.distance_tiebreak = request.distance_tiebreak();
  planning.search.blocker_subgoals = request.blocker_subgoals();
  planning.search.helpful_actions = request.helpful_actions();
  planning.world.share_roadmaps = request.shared_roadmaps();
  planning.improve = request.improve();
  planning.portfolio.enabled = request.portfolio();
  planning.search.threads = options_.threads;
  planning.cancel = cancel;
  std::shared_ptr<roadmap_rpc::DistributedRoadmapBackend> backend;
  nlohmann::json team;  // how many roadmap workers this request had, when not what was asked for
  bool local_roadmaps = false;
  if (pool_) {
    // --min-workers is a start-up wait: until the team has formed once, a request waits up to
    // worker_wait for it. Below it the request goes on with the workers there are, with none in
    // this process.
    // Once formed, it waits only for the workers that can come back (being re-admitted after a stall
    // or a pause), never for a dead one.
    const bool formed = team_formed_.load();
    const std::size_t want =
        formed ? std::min(options_.min_workers, std::max<std::size_t>(1, pool_->recoverableWorkers()))
               : options_.min_workers;
    const auto wait = options_.worker_wait;
    (void)pool_->waitForWorkers(want, Deadline::in(wait, cancel));  // what it found is read below
    if (cancel.isCancelled()) return resultOf(id, kExitUnavailable, cancelled("request cancelled"));
    const std::size_t usable = pool_->usableWorkers().size();
    local_roadmaps = usable == 0;
    if (usable >= options_.min_workers) team_formed_ = true;
    if (usable < options_.min_workers) {
      team = {{"min_workers", options_.min_workers},
              {"usable_workers", usable},
              {"roadmaps",
               usable == 0 ? "grown in the coordinator (no roadmap worker)" : "on the workers there are"}};
      spdlog::warn("coordinator {}: request {}: {} of {} roadmap worker(s) usable{}", options_.id, id, usable,
                   options_.min_workers, usable == 0 ? ": growing roadmaps in process" : "");
    }
  }
  if (pool_ && !local_roadmaps) {
    pool_->setScene(request.scene().name(), request.scene().text(), request.scene_files());
    backend = std::make_shared<roadmap_rpc::DistributedRoadmapBackend>(pool_, cancel);
    planning.roadmaps = backend;
    planning.extra_validation = [backend](const plan::PlanFile& plan, nlohmann::json& statistics) {
      return backend->validatePlan(plan, statistics);
    };
  }
  if (!options_.task_worker.empty()) {
    RemoteHeuristicSpec spec;
    spec.worker_id = options_.task_worker == "any" ? std::string() : options_.task_worker;
    spec.problem_id = options_.id + "-" + id;
    spec.domain_name = request.domain().name();
    spec.domain_text = request.domain().text();
    spec.problem_name = request.problem().name();
    spec.problem_text = request.problem().text();
    auto participant = participant_;
    auto presence = task_presence_;
    auto wait = options_.worker_wait;
    planning.heuristic = [participant, presence, spec, wait, cancel, this](
                             const symbolic::GroundTask& task) -> std::shared_ptr<hybrid::HeuristicService> {
      auto remote = RemoteHeuristic::create(participant, *presence, task, spec, Deadline::in(wait, cancel));
      if (!remote.isOk()) {
        spdlog::warn("coordinator {}: no task worker for the heuristic ({}); computing it in process",
                     options_.id, remote.status().toString());
        return nullptr;
      }
      spdlog::info("coordinator {}: heuristic from task worker {}", options_.id, (*remote)->workerId());
      return std::shared_ptr<hybrid::HeuristicService>(std::move(*remote));
    };
  }
  auto progress = [&](const hybrid::SearchStats& s, std::size_t frontier) {
    plan_service::PlanProgress p;
    p.protocol_version(transport::protocolVersion());
    p.request_id(id);
    p.seconds(s.seconds);
    p.expansions(s.expansions);
    p.frontier(static_cast<std::uint32_t>(frontier));
    p.roadmap_nodes(s.roadmap_nodes);
    p.best_h(s.best_h);
    p.back_propagations(s.back_propagations);
    p.learning_actions(s.learning_actions);
    (void)progress_->write(p);
    if (extra_progress) extra_progress(s, frontier);
  };
  auto outcome = hybrid::runPlanningPipeline(planning, progress);
  plan_service::PlanResult result = resultOf(id, outcome.exit_code, outcome.status);
  if (shutting_down_ && !outcome.plan) {
    result = resultOf(
        id, kExitUnavailable,
        unavailable("coordinator " + options_.id + " shut down (SIGTERM/SIGINT) during the request"));
  }
  result.diagnostics(outcome.diagnostics);
  result.schedule_warning(outcome.schedule_warning);
  result.sequential_duration(outcome.sequential_duration);
  nlohmann::json statistics = backend ? backend->statistics() : nlohmann::json{{"embedded_roadmaps", true}};
  if (!team.is_null()) statistics["team"] = team;
  // Input errors name the client's files, not the temporary copies.
  auto client_names = [&](std::string text) {
    for (const auto& [path, name] :
         {std::pair{*scene_path, request.scene().name()}, std::pair{*domain_path, request.domain().name()},
          std::pair{*problem_path, request.problem().name()}}) {
      for (auto pos = text.find(path); pos != std::string::npos; pos = text.find(path, pos + name.size()))
        text.replace(pos, path.size(), name);
    }
    return text;
  };
  result.diagnostics(client_names(result.diagnostics()));
  result.status_text(client_names(result.status_text()));
  if (outcome.plan) {
    plan::PlanFile plan = *outcome.plan;
    plan.statistics["distributed"] = statistics;
    result.plan_json(plan::planToJson(plan).dump());
  }
  result.statistics_json(statistics.dump());
  spdlog::info("coordinator {}: request {} done: exit {} {}", options_.id, id, result.exit_code(),
               outcome.plan ? "(plan)" : result.status_text());
  return result;
}

}  // namespace asymov::coordinator
