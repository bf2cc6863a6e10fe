// asymov-coordinator: serves plan requests over DDS (idl/plan_service.idl; `asymov plan
// --distributed` is its client) with the roadmaps grown by the roadmap workers found through
// presence. Prints "READY <id>" once it serves; on SIGTERM/SIGINT the running request gets an
// UNAVAILABLE result and the process exits 0. Exit codes: 30 bad flags, 40 DDS cannot be set up.
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "asymov/core/exit_codes.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/transport_options.h"
#include "coordinator_service.h"
#include "ros2_frontend.h"

int main(int argc, char** argv) {
  using namespace asymov;
  // Block the termination signals before any thread starts, so that only sigwait sees them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  CLI::App app{"asymov-coordinator: the aSyMov search as a service, roadmaps grown by roadmap workers"};
  coordinator::CoordinatorOptions options;
  options.id = "coordinator-" + std::to_string(::getpid());
  double worker_wait = 10, worker_timeout = 20;
  app.add_option("--id", options.id, "coordinator id (default coordinator-<pid>)");
  app.add_option("--min-workers", options.min_workers, "roadmap workers a request waits for (default 1)")
      ->check(CLI::Range(0, 1000));
  app.add_option("--worker-wait", worker_wait, "seconds a request waits for --min-workers workers (default 10)")
      ->check(CLI::Range(0.0, 3600.0));
  app.add_option("--worker-timeout", worker_timeout,
                 "seconds one roadmap request may take on one worker before it counts as hung (default 20)")
      ->check(CLI::Range(0.1, 3600.0));
  app.add_flag("--embedded-roadmaps", options.embedded_roadmaps, "grow the roadmaps in this process (no workers)");
  app.add_option("--work-dir", options.work_dir, "folder for the per-request temporary files");
  app.add_option("--task-worker", options.task_worker,
                 "compute the search heuristic on a task worker: 'any' or a worker id (default: in process)");
  bool ros2 = false;
  app.add_flag("--ros2", ros2,
               "also serve ROS 2 nodes: publish the scene and each plan (nav_msgs/Path, MarkerArray) and take "
               "asymov_msgs/PlanRequest (docs/ros2.md)");
  transport::TransportFlagValues flags;
  transport::addTransportFlags(app, flags);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : kExitInputError;
  }
  options.worker_wait = std::chrono::milliseconds(static_cast<long>(worker_wait * 1000));
  options.worker_timeout = std::chrono::milliseconds(static_cast<long>(worker_timeout * 1000));
  auto transport_options = transport::resolveTransportOptions(flags);
  if (!transport_options.isOk()) {
    std::fprintf(stderr, "asymov-coordinator: %s\n", transport_options.status().toString().c_str());
    return kExitInputError;
  }
  auto participant = transport::ParticipantFactory::create(*transport_options, "coordinator-" + options.id);
  if (!participant.isOk()) {
    std::fprintf(stderr, "asymov-coordinator: %s\n", participant.status().toString().c_str());
    return kExitUnavailable;
  }
  auto service = coordinator::CoordinatorService::create(*participant, options);
  if (!service.isOk()) {
    std::fprintf(stderr, "asymov-coordinator: %s\n", service.status().toString().c_str());
    return kExitUnavailable;
  }
  std::unique_ptr<coordinator::Ros2Frontend> ros2_frontend;
  if (ros2) {
    auto frontend = coordinator::Ros2Frontend::create(*participant, **service);
    if (!frontend.isOk()) {
      std::fprintf(stderr, "asymov-coordinator: --ros2: %s\n", frontend.status().toString().c_str());
      return kExitUnavailable;
    }
    ros2_frontend = std::move(*frontend);
  }
  std::printf("READY %s (domain %u, %s%s)\n", options.id.c_str(), transport_options->domain_id,
              options.embedded_roadmaps ? "embedded roadmaps" : "roadmap workers", ros2 ? ", ROS 2 bridge" : "");
  std::fflush(stdout);
  int sig = 0;
  sigwait(&signals, &sig);
  std::fprintf(stderr, "asymov-coordinator %s: signal %d, stopping\n", options.id.c_str(), sig);
  (*service)->shutdown();
  ros2_frontend.reset();
  service->reset();
  return 0;
}
