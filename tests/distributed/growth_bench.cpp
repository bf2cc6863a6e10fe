// distributed_growth_bench: roadmap growth throughput with 1 vs N roadmap workers (real processes,
// one handler thread each) driven by the coordinator's WorkerPool — the same grow requests (every
// robot and composed robot of a scene, each grown to --nodes nodes, distinct seeds) timed end to end.
// Prints nodes/s per configuration and the speed-up. Not a ctest (figures, no assertions).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "asymov/core/diagnostics.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/roadmap_rpc/roadmap_codec.h"
#include "asymov/roadmap_rpc/worker_pool.h"
#include "asymov/transport/participant.h"
#include "child_process.h"

using namespace asymov;

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Seconds to grow every body on `workers` workers; nodes grown in *nodes.
double run(int workers, const std::string& scene_path,
           const std::vector<std::pair<std::string, bool>>& bodies, int n_nodes, std::uint32_t domain,
           std::uint64_t* nodes) {
  using transport::testing::ChildProcess;
  const auto dir =
      std::filesystem::temp_directory_path() / ("asymov_growth_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::vector<std::unique_ptr<ChildProcess>> children;
  std::vector<std::string> ids;
  for (int i = 0; i < workers; ++i) {
    const std::string id =
        "bench-w" + std::to_string(i) + "-" + std::to_string(::getpid()) + "-" + std::to_string(workers);
    ids.push_back(id);
    children.push_back(std::make_unique<ChildProcess>(
        ROADMAP_WORKER_BIN,
        std::vector<std::string>{"--id", id, "--threads", "1", "--domain", std::to_string(domain)},
        (dir / (id + ".log")).string()));
    if (!children.back()->waitForLog("READY", std::chrono::seconds(30)))
      std::fprintf(stderr, "worker did not start\n");
  }
  transport::TransportOptions options;
  options.domain_id = domain;
  auto participant = transport::ParticipantFactory::create(options, "growth-bench");
  if (!participant.isOk()) return -1;
  auto pool = roadmap_rpc::WorkerPool::create(*participant);
  if (!pool.isOk()) return -1;
  // This configuration's workers only (a worker of the previous one may still look alive).
  const Deadline ready = Deadline::in(std::chrono::seconds(30));
  while (true) {
    const auto usable = (*pool)->usableWorkers();
    std::size_t found = 0;
    for (const auto& id : ids) found += std::count(usable.begin(), usable.end(), id) ? 1 : 0;
    if (found == ids.size()) break;
    if (ready.expired()) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  (*pool)->setScene(scene_path, readFile(scene_path));
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::shared_ptr<roadmap_rpc::WorkerPool::Ticket>> tickets;
  std::uint64_t seed = 1;
  for (const auto& [body, transfer] : bodies) {
    roadmap_rpc::GrowRequest request;
    request.protocol_version(transport::protocolVersion());
    request.body(body);
    request.transfer(transfer);
    roadmap::RoadmapSettings settings;
    settings.seed = seed++;
    settings.max_consecutive_failures = 2000;
    request.settings(roadmap_rpc::settingsToWire(settings));
    request.n_nodes(static_cast<std::uint32_t>(n_nodes));
    roadmap_rpc::PoolRequest pool_request;
    pool_request.method = roadmap_rpc::kGrowMethod;
    pool_request.payload = roadmap_rpc::encodeMessage(request);
    pool_request.deadline = Deadline::in(std::chrono::seconds(600));
    tickets.push_back((*pool)->submit(std::move(pool_request)));
  }
  *nodes = 0;
  for (auto& t : tickets) {
    auto response = roadmap_rpc::WorkerPool::wait(t);
    if (!response.payload.isOk()) {
      std::fprintf(stderr, "grow failed: %s\n", response.payload.status().toString().c_str());
      continue;
    }
    auto reply = roadmap_rpc::decodeMessage<roadmap_rpc::GrowReply>(*response.payload, "grow reply");
    if (reply.isOk()) *nodes += reply->nodes_added();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("  %d worker(s): requests per worker %s\n", workers,
              (*pool)->statistics()["workers"].dump().c_str());
  pool->reset();
  children.clear();
  std::filesystem::remove_all(dir);
  return seconds;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"distributed_growth_bench: roadmap growth with 1 vs N roadmap workers"};
  std::string scene = std::string(ASYMOV_PROBLEMS_DIR) + "/b1/scene.yaml";
  int n_nodes = 400, workers = 2;
  std::uint32_t domain = 80 + static_cast<std::uint32_t>(::getpid() % 10);
  app.add_option("--scene", scene, "scene YAML (every robot and composed robot is grown)");
  app.add_option("--nodes", n_nodes, "nodes per roadmap");
  app.add_option("--workers", workers, "the N of 1 vs N");
  app.add_option("--domain", domain, "DDS domain");
  CLI11_PARSE(app, argc, argv);
  Diagnostics diagnostics;
  auto loaded = geometry::loadScene(scene, diagnostics);
  if (!loaded.isOk()) {
    std::fprintf(stderr, "%s", diagnostics.toString().c_str());
    return 30;
  }
  auto world = geometry::CollisionWorld::create(*loaded);
  if (!world.isOk()) return 30;
  std::vector<std::pair<std::string, bool>> bodies;
  for (const auto& r : loaded->robots) bodies.emplace_back(r.name, false);
  for (const auto& r : loaded->robots) {
    for (const auto& o : loaded->objects) {
      if ((*world)->composedBody(r.name, o.name) != geometry::kNoBody)
        bodies.emplace_back(r.name + "-" + o.name, true);
    }
  }
  std::printf("scene %s: %zu roadmaps x %d nodes\n", scene.c_str(), bodies.size(), n_nodes);
  std::uint64_t nodes1 = 0, nodesN = 0;
  const double t1 = run(1, scene, bodies, n_nodes, domain, &nodes1);
  const double tN = run(workers, scene, bodies, n_nodes, domain, &nodesN);
  std::printf("1 worker : %.2f s, %llu nodes, %.0f nodes/s\n", t1, static_cast<unsigned long long>(nodes1),
              nodes1 / t1);
  std::printf("%d workers: %.2f s, %llu nodes, %.0f nodes/s\n", workers, tN,
              static_cast<unsigned long long>(nodesN), nodesN / tN);
  std::printf("speed-up %.2fx (goal >= 1.8x with 2 workers on 2 cores)\n", (nodesN / tN) / (nodes1 / t1));
  return 0;
}
