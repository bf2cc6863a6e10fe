// asymov-roadmap-worker: serves roadmaps over DDS (RpcServer, role "roadmap"; methods of
// idl/roadmap.idl) until SIGTERM or SIGINT. Prints "READY <id>" once the server exists.
// Exit codes: 0 after a signal, 30 on bad flags, 40 when DDS cannot be set up.
#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>

#include "asymov/ros2/graph_node.h"
#include "asymov/transport/service_main.h"
#include "roadmap_worker_app.h"

int main(int argc, char** argv) {
  using namespace asymov;
  roadmap_worker::RoadmapWorkerOptions options;
  transport::ServiceMainSpec spec;
  spec.program = "asymov-roadmap-worker";
  spec.description = "roadmaps of the geometric planner over DDS";
  spec.id_prefix = "roadmap";
  // Longer than the 2 s participant lease of the profiles: its peers have dropped it by then.
  spec.restart_after_pause = std::chrono::milliseconds(3000);
  ros2::GraphNodeFlags ros2_flags;
  spec.add_flags = [&options, &ros2_flags](CLI::App& app) {
    ros2::addGraphNodeFlags(app, ros2_flags);
    app.add_option("--threads", options.threads, "request handler threads")->check(CLI::Range(1, 64));
    app.add_option("--roadmap-dir", options.roadmap_dir,
                   "persist every roadmap state grown for a coordinator here (reloaded after a restart)");
    app.add_option("--grow-delay-ms", options.grow_delay_ms,
                   "wait this long before each grow (simulates a slow host; fault tests)")
        ->check(CLI::Range(0, 600000));
  };
  spec.start = [&options, &ros2_flags](const std::shared_ptr<transport::Participant>& participant,
                                       const std::string& id) -> StatusOr<transport::RunningService> {
    options.worker_id = id;
    if (!options.roadmap_dir.empty()) {
      std::error_code error;
      std::filesystem::create_directories(options.roadmap_dir, error);
      if (error || !std::filesystem::is_directory(options.roadmap_dir)) {
        return invalidArgument("--roadmap-dir " + options.roadmap_dir + ": cannot create the directory (" +
                               error.message() + ")");
      }
    }
    auto worker = roadmap_worker::RoadmapWorkerApp::create(participant, options);
    if (!worker.isOk()) return worker.status();
    std::shared_ptr<roadmap_worker::RoadmapWorkerApp> app(std::move(*worker));
    auto node = ros2::startGraphNode(participant, ros2_flags, id);
    if (!node.isOk()) return node.status();
    const std::size_t threads = options.threads;
    const std::string ros2 = *node ? ", ROS 2 node " + (*node)->nodeName() : std::string();
    return transport::RunningService{
        std::make_shared<std::pair<decltype(app), std::shared_ptr<ros2::GraphNode>>>(app, std::move(*node)),
        [app, threads, ros2] {
          return std::to_string(threads) + " threads, " + std::to_string(app->roadmapCount()) + " roadmaps" +
                 ros2;
        }};
  };
  return transport::serviceMain(argc, argv, spec);
}
