// asymov-task-worker: serves the symbolic engine over DDS (RpcServer, role "task"; methods of
// idl/task.idl) until SIGTERM or SIGINT. Prints "READY <id>" once the server exists.
// Exit codes: 0 after a signal, 30 on bad flags, 40 when DDS cannot be set up.
#include <CLI/CLI.hpp>
#include <chrono>
#include <memory>
#include <string>

#include "asymov/transport/service_main.h"
#include "task_worker_app.h"

int main(int argc, char** argv) {
  using namespace asymov;
  task_worker::TaskWorkerOptions options;
  transport::ServiceMainSpec spec;
  spec.program = "asymov-task-worker";
  spec.description = "batched heuristic evaluation and symbolic queries over DDS";
  spec.id_prefix = "task";
  // Longer than the 2 s participant lease of the profiles: its peers have dropped it by then.
  spec.restart_after_pause = std::chrono::milliseconds(3000);
  spec.add_flags = [&options](CLI::App& app) {
    app.add_option("--threads", options.threads, "request handler threads")->check(CLI::Range(1, 64));
  };
  spec.start = [&options](const std::shared_ptr<transport::Participant>& participant,
                          const std::string& id) -> StatusOr<transport::RunningService> {
    options.worker_id = id;
    auto worker = task_worker::TaskWorkerApp::create(participant, options);
    if (!worker.isOk()) return worker.status();
    std::shared_ptr<task_worker::TaskWorkerApp> app(std::move(*worker));
    const std::size_t threads = options.threads;
    return transport::RunningService{app, [app, threads] {
                                       return std::to_string(threads) + " threads, " +
                                              std::to_string(app->problemCount()) + " problems loaded";
                                     }};
  };
  return transport::serviceMain(argc, argv, spec);
}
