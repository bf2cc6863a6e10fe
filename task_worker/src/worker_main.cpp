// asymov-task-worker: serves the symbolic engine over DDS (RpcServer, role "task"; methods of
// idl/task.idl) until SIGTERM or SIGINT. Prints "READY <id>" once the server exists.
// Exit codes: 0 after a signal, 30 on bad flags, 40 when DDS cannot be set up.
#include <CLI/CLI.hpp>
#include <chrono>
#include <memory>
#include <string>
#include <utility>

#include "asymov/ros2/graph_node.h"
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
  ros2::GraphNodeFlags ros2_flags;
  spec.add_flags = [&options, &ros2_flags](CLI::App& app) {
    ros2::addGraphNodeFlags(app, ros2_flags);
    app.add_option("--threads", options.threads, "request handler threads")->check(CLI::Range(1, 64));
  };
  spec.start = [&options, &ros2_flags](const std::shared_ptr<transport::Participant>& participant,
                                       const std::string& id) -> StatusOr<transport::RunningService> {
    options.worker_id = id;
    auto worker = task_worker::TaskWorkerApp::create(participant, options);
    if (!worker.isOk()) return worker.status();
    std::shared_ptr<task_worker::TaskWorkerApp> app(std::move(*worker));
    auto node = ros2::startGraphNode(participant, ros2_flags, id);
    if (!node.isOk()) return node.status();
    const std::size_t threads = options.threads;
    const std::string ros2 = *node ? ", ROS 2 node " + (*node)->nodeName() : std::string();
    return transport::RunningService{
        std::make_shared<std::pair<decltype(app), std::shared_ptr<ros2::GraphNode>>>(app, std::move(*node)),
        [app, threads, ros2] {
          return std::to_string(threads) + " threads, " + std::to_string(app->problemCount()) +
                 " problems loaded" + ros2;
        }};
  };
  return transport::serviceMain(argc, argv, spec);
}
