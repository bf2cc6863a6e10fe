// ros2_gateway_harness: the asymov side of the ROS 2 interop test until asymov-coordinator --ros2
// takes its place. A Ros2Bridge on a Fast DDS participant; each PlanRequest is written to
// OUT/<n>/ (its three files, by the names it gives), its scene published, planned with the real
// runPlanningPipeline, answered with progress, the plan markers, the robot paths and a PlanResult.
// Exits 0 after answering --requests requests (and their acknowledgement) once the requester left or
// --linger seconds passed, 2 on --timeout.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "asymov/core/exit_codes.h"
#include "asymov/geometry/scene_loader.h"
#include "asymov/hybrid/planning_pipeline.h"
#include "asymov/ros2/ros2_bridge.h"

namespace fs = std::filesystem;
using namespace asymov;

namespace {

// A file name from a request, reduced to a plain name inside the request's folder.
std::string safeFileName(const std::string& given, const std::string& fallback) {
  std::string name = fs::path(given).filename().string();
  if (name.empty() || name == "." || name == "..") return fallback;
  return name;
}

bool writeFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  return static_cast<bool>(out);
}

// Publishing is best effort here: a failed write is logged, the request still gets its result.
void logIfFailed(const Status& status) {
  if (!status.isOk()) spdlog::error("harness: {}", status.toString());
}

ros2::PlanResultMsg answer(ros2::Ros2Bridge& bridge, const ros2::PlanRequestMsg& request,
                           const fs::path& dir) {
  const auto started = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  logIfFailed(bridge.publishProgress({request.correlation_id, 0.0, 0, 0, "accepted"}));

  hybrid::PlanningRequest planning;
  fs::create_directories(dir);
  planning.scene_file = (dir / safeFileName(request.scene_file_name, "scene.yaml")).string();
  planning.domain_file = (dir / safeFileName(request.domain_file_name, "domain.pddl")).string();
  planning.problem_file = (dir / safeFileName(request.problem_file_name, "problem.pddl")).string();
  ros2::PlanResultMsg result;
  result.correlation_id = request.correlation_id;
  if (!writeFile(planning.scene_file, request.scene_yaml) ||
      !writeFile(planning.domain_file, request.domain_pddl) ||
      !writeFile(planning.problem_file, request.problem_pddl)) {
    result.exit_code = kExitInternalError;
    result.status = "cannot write the request's files under " + dir.string();
    return result;
  }
  // The scene first (also announces the robots' path topics), so that ROS 2 subscribers match the path
  // writers while the search runs.
  {
    Diagnostics diagnostics;
    auto scene = geometry::loadScene(planning.scene_file, diagnostics);
    if (scene.isOk()) logIfFailed(bridge.publishScene(*scene));
  }
  if (request.seed != 0) planning.world.seed = request.seed;
  if (request.time_limit > 0) planning.time_limit = request.time_limit;

  auto outcome =
      hybrid::runPlanningPipeline(planning, [&](const hybrid::SearchStats& stats, std::size_t frontier) {
        logIfFailed(
            bridge.publishProgress({request.correlation_id, elapsed(), stats.expansions, stats.roadmap_nodes,
                                    "searching, frontier " + std::to_string(frontier)}));
      });
  if (!outcome.plan) {
    result.exit_code = outcome.exit_code;
    result.status = outcome.status.toString();
    result.diagnostics = outcome.diagnostics;
  } else {
    logIfFailed(bridge.publishPlan(*outcome.plan));
    result = ros2::solvedResult(request.correlation_id, *outcome.plan);
  }
  logIfFailed(bridge.publishProgress({request.correlation_id, elapsed(), outcome.stats.expansions,
                                      outcome.stats.roadmap_nodes,
                                      "done, exit code " + std::to_string(result.exit_code)}));
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"asymov ROS 2 gateway test harness (Ros2Bridge + runPlanningPipeline)"};
  std::string out_dir;
  int requests = 1;
  double timeout = 120;
  transport::TransportFlagValues flags;
  app.add_option("--out", out_dir, "folder the received requests are written to")->required();
  app.add_option("--requests", requests, "exit after answering this many requests")
      ->check(CLI::PositiveNumber);
  app.add_option("--timeout", timeout, "give up after this many seconds (exit 2)")
      ->check(CLI::PositiveNumber);
  double linger = 3;
  app.add_option("--linger", linger, "after the last answer, stay at most this long for late subscribers")
      ->check(CLI::NonNegativeNumber);
  transport::addTransportFlags(app, flags);
  CLI11_PARSE(app, argc, argv);
  if (!flags.transport) flags.transport = "udp-only";  // Cyclone DDS peers do not speak Fast DDS SHM
  auto options = transport::resolveTransportOptions(flags);
  if (!options.isOk()) {
    std::fprintf(stderr, "ros2_gateway_harness: %s\n", options.status().toString().c_str());
    return kExitInputError;
  }
  auto bridge = ros2::Ros2Bridge::create(*options, "asymov_ros2_gateway_harness");
  if (!bridge.isOk()) {
    std::fprintf(stderr, "ros2_gateway_harness: %s\n", bridge.status().toString().c_str());
    return kExitUnavailable;
  }

  std::mutex mutex;
  std::condition_variable arrived;
  std::deque<ros2::PlanRequestMsg> queue;
  (*bridge)->onPlanRequest([&](const ros2::PlanRequestMsg& request) {
    std::lock_guard lock(mutex);
    queue.push_back(request);
    arrived.notify_one();
  });
  std::printf("ros2_gateway_harness: ready on domain %u\n", options->domain_id);
  std::fflush(stdout);

  const Deadline deadline = Deadline::in(std::chrono::duration<double>(timeout));
  for (int answered = 0; answered < requests;) {
    ros2::PlanRequestMsg request;
    {
      std::unique_lock lock(mutex);
      arrived.wait_for(lock, std::chrono::milliseconds(100), [&] { return !queue.empty(); });
      if (queue.empty()) {
        if (deadline.expired()) {
          std::fprintf(stderr, "ros2_gateway_harness: timeout after %d of %d requests\n", answered, requests);
          return 2;
        }
        continue;
      }
      request = std::move(queue.front());
      queue.pop_front();
    }
    ++answered;
    std::printf("ros2_gateway_harness: request '%s'\n", request.correlation_id.c_str());
    if (!(*bridge)->waitForRequester(request, deadline.within(std::chrono::seconds(5)))) {
      std::printf(
          "ros2_gateway_harness: the requester's result reader is not matched yet, answering anyway\n");
    }
    if (Status s = (*bridge)->publishAccepted(request.correlation_id); !s.isOk()) {
      std::fprintf(stderr, "ros2_gateway_harness: %s\n", s.toString().c_str());
    }
    auto result = answer(**bridge, request, fs::path(out_dir) / std::to_string(answered));
    std::ofstream(fs::path(out_dir) / std::to_string(answered) / "correlation_id") << request.correlation_id;
    if (Status s = (*bridge)->publishResult(result); !s.isOk()) {
      std::fprintf(stderr, "ros2_gateway_harness: %s\n", s.toString().c_str());
    }
    std::printf("ros2_gateway_harness: answered '%s' with exit code %d\n", request.correlation_id.c_str(),
                result.exit_code);
    std::fflush(stdout);
  }
  if (!(*bridge)->waitForAcknowledgments(deadline.within(std::chrono::seconds(10)))) {
    std::fprintf(stderr, "ros2_gateway_harness: not every reader acknowledged the results\n");
  }
  // Stay (serving the latched scene, plan and paths to late subscribers) until the requester left or
  // --linger seconds passed (Fast DDS notices a Cyclone DDS peer leaving only at its lease expiry).
  const Deadline linger_end = deadline.within(std::chrono::duration<double>(linger));
  while ((*bridge)->requestPublishers() > 0 && !linger_end.expired()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return 0;
}
