// asymov-roadmap-worker: serves roadmaps over DDS (RpcServer, role "roadmap"; methods of
// idl/roadmap.idl) until SIGTERM or SIGINT; --roadmap-dir persists the coordinator's roadmaps.
// Prints "READY <id>" once the server exists.
// Exit codes: 0 after a signal, 30 on bad flags, 40 when DDS cannot be set up.
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <string>

#include "asymov/core/exit_codes.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/transport_options.h"
#include "roadmap_worker_app.h"

int main(int argc, char** argv) {
  using namespace asymov;
  // Block the termination signals before any thread starts, so that only sigwait sees them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  CLI::App app{"asymov-roadmap-worker: roadmaps of the geometric planner over DDS"};
  roadmap_worker::RoadmapWorkerOptions options;
  options.worker_id = "roadmap-" + std::to_string(::getpid());
  app.add_option("--id", options.worker_id, "worker id clients address (default roadmap-<pid>)");
  app.add_option("--threads", options.threads, "request handler threads")->check(CLI::Range(1, 64));
  app.add_option("--roadmap-dir", options.roadmap_dir,
                 "persist every roadmap state grown for a coordinator here (reloaded after a restart)");
  app.add_option("--grow-delay-ms", options.grow_delay_ms,
                 "wait this long before each grow (simulates a slow host; fault tests)")
      ->check(CLI::Range(0, 600000));
  transport::TransportFlagValues flags;
  transport::addTransportFlags(app, flags);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : kExitInputError;
  }
  if (!options.roadmap_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(options.roadmap_dir, error);
    if (error || !std::filesystem::is_directory(options.roadmap_dir)) {
      std::fprintf(stderr, "asymov-roadmap-worker: --roadmap-dir %s: cannot create the directory (%s)\n",
                   options.roadmap_dir.c_str(), error.message().c_str());
      return kExitInputError;
    }
  }
  auto transport_options = transport::resolveTransportOptions(flags);
  if (!transport_options.isOk()) {
    std::fprintf(stderr, "asymov-roadmap-worker: %s\n", transport_options.status().toString().c_str());
    return kExitInputError;
  }
  auto participant = transport::ParticipantFactory::create(*transport_options, "roadmap-worker-" + options.worker_id);
  if (!participant.isOk()) {
    std::fprintf(stderr, "asymov-roadmap-worker: %s\n", participant.status().toString().c_str());
    return kExitUnavailable;
  }
  auto worker = roadmap_worker::RoadmapWorkerApp::create(*participant, options);
  if (!worker.isOk()) {
    std::fprintf(stderr, "asymov-roadmap-worker: %s\n", worker.status().toString().c_str());
    return worker.status().code() == StatusCode::kInvalidArgument ? kExitInputError : kExitUnavailable;
  }
  std::printf("READY %s (domain %u, %zu threads)\n", options.worker_id.c_str(), transport_options->domain_id,
              options.threads);
  std::fflush(stdout);
  int sig = 0;
  sigwait(&signals, &sig);
  std::fprintf(stderr, "asymov-roadmap-worker %s: signal %d, %zu roadmaps, stopping\n", options.worker_id.c_str(),
               sig, (*worker)->roadmapCount());
  worker->reset();
  return 0;
}
