// asymov-coordinator: serves plan requests over DDS (idl/plan_service.idl; `asymov plan
// --distributed` is its client) with the roadmaps grown by the roadmap workers found through
// presence. Prints "READY <id>" once it serves; on SIGTERM/SIGINT the running request gets an
// UNAVAILABLE result and the process exits 0. Exit codes: 30 bad flags, 40 DDS cannot be set up.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <memory>
#include <string>
#include <thread>

#include "asymov/transport/service_main.h"
#include "coordinator_service.h"
#include "ros2_frontend.h"

namespace {

// The running coordinator: on destruction the running request is answered first (shutdown), then
// the ROS 2 frontend and the service go.
struct Running {
  std::unique_ptr<asymov::coordinator::CoordinatorService> service;
  std::unique_ptr<asymov::coordinator::Ros2Frontend> ros2;
  ~Running() {
    service->shutdown();
    ros2.reset();
    service.reset();
  }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace asymov;
  coordinator::CoordinatorOptions options;
  double worker_wait = 10, worker_timeout = 20;
  bool ros2 = false;
  asymov::ros2::Ros2Options ros2_options;
  ros2_options.node_name = "coordinator";
  transport::ServiceMainSpec spec;
  spec.program = "asymov-coordinator";
  spec.description = "the aSyMov search as a service, roadmaps grown by roadmap workers";
  spec.id_prefix = "coordinator";
  spec.duplicate_id_wait = std::chrono::milliseconds(800);
  // Stopped longer than the participant lease less one announcement (2 s - 0.5 s in the shipped
  // profiles), its peers may have dropped it, and Fast DDS was seen to leave such a participant
  // half-matched: requests from clients or replies from workers never arrive, over SHM and UDP
  // alike. The coordinator then starts afresh like the workers do: the request in progress is
  // cancelled (its client, which saw the coordinator lost, sends it again to the new participant).
  // A gap without SIGCONT (a frozen VM, a debugger) counts from 3 s, as for the workers.
  spec.restart_after_stop = std::chrono::milliseconds(1500);
  spec.restart_after_pause = std::chrono::milliseconds(3000);
  spec.add_flags = [&](CLI::App& app) {
    app.add_option(
           "--min-workers", options.min_workers,
           "roadmap workers the first requests wait for until the team has formed once; later requests go on "
           "with the workers there are, or grow roadmaps in process with none (default 1)")
        ->check(CLI::Range(0, 1000));
    app.add_option(
           "--worker-wait", worker_wait,
           "seconds a request waits for --min-workers workers before the team has formed (default 10)")
        ->check(CLI::Range(0.0, 3600.0));
    app.add_option("--worker-timeout", worker_timeout,
                   "seconds one roadmap request may take on one worker before it counts as hung (default 20)")
        ->check(CLI::Range(0.1, 3600.0));
    app.add_flag("--embedded-roadmaps", options.embedded_roadmaps,
                 "grow the roadmaps in this process (no workers)");
    app.add_option("--work-dir", options.work_dir, "folder for the per-request temporary files");
    options.threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
    app.add_option("--threads", options.threads,
                   "threads of the in-process heuristic (default: the machine's cores; the plan is the same "
                   "for any number)")
        ->check(CLI::Range(1, 256));
    app.add_option(
        "--task-worker", options.task_worker,
        "compute the search heuristic on a task worker: 'any' or a worker id (default: in process)");
    app.add_flag(
        "--ros2", ros2,
        "also serve ROS 2 nodes: publish the scene and each plan (nav_msgs/Path, MarkerArray) and take "
        "asymov_msgs/PlanRequest (docs/ros2.md)");
    app.add_option("--ros-namespace", ros2_options.ros_namespace,
                   "--ros2: ROS 2 namespace of the topics (default asymov: /asymov/plan_request, ...)");
    app.add_option("--frame-id", ros2_options.frame_id,
                   "--ros2: frame of every published pose (default map)");
  };
  spec.start = [&](const std::shared_ptr<transport::Participant>& participant,
                   const std::string& id) -> StatusOr<transport::RunningService> {
    options.id = id;
    options.worker_wait = std::chrono::milliseconds(static_cast<long>(worker_wait * 1000));
    options.worker_timeout = std::chrono::milliseconds(static_cast<long>(worker_timeout * 1000));
    auto service = coordinator::CoordinatorService::create(participant, options);
    if (!service.isOk()) return service.status();
    auto running = std::make_shared<Running>();
    running->service = std::move(*service);
    if (ros2) {
      auto frontend = coordinator::Ros2Frontend::create(participant, *running->service, ros2_options);
      if (!frontend.isOk()) return Status(frontend.status().code(), "--ros2: " + frontend.status().message());
      running->ros2 = std::move(*frontend);
    }
    std::string what = options.embedded_roadmaps ? "embedded roadmaps" : "roadmap workers";
    if (!options.task_worker.empty()) what += ", heuristic on task worker " + options.task_worker;
    if (ros2) what += ", ROS 2 bridge";
    return transport::RunningService{running, [what] { return what; }};
  };
  return transport::serviceMain(argc, argv, spec);
}
