// task_worker_dds_bench: h_FF evaluations per second in process vs over DDS through a real
// asymov-task-worker child process (batches of --batch states, and one state per call). Prints a
// small table; not a ctest. Usage: task_worker_dds_bench [--domain-file D --problem-file P]
// [--batch 100] [--seconds 2] [--domain N].
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>

#include "asymov/symbolic/heuristic.h"
#include "asymov/symbolic/task.h"
#include "asymov/symbolic_rpc/task_client.h"
#include "asymov/transport/participant.h"
#include "child_process.h"

namespace {

using namespace asymov;
using Clock = std::chrono::steady_clock;

std::vector<symbolic::State> sampleStates(const symbolic::GroundTask& task, std::size_t count) {
  std::mt19937 rng(1);
  std::vector<symbolic::State> states;
  std::vector<symbolic::ActionId> applicable;
  symbolic::State s = task.initialState();
  while (states.size() < count) {
    states.push_back(s);
    task.applicable(s, applicable);
    if (applicable.empty() || rng() % 20 == 0) {
      s = task.initialState();
    } else {
      s = task.successor(s, applicable[rng() % applicable.size()]);
    }
  }
  return states;
}

// Runs `round` (which evaluates `per_round` states) until `seconds` pass; evaluations per second.
template <typename Round>
double rate(double seconds, std::size_t per_round, Round round) {
  auto start = Clock::now();
  std::size_t done = 0;
  while (std::chrono::duration<double>(Clock::now() - start).count() < seconds) {
    if (!round()) return -1;
    done += per_round;
  }
  return static_cast<double>(done) / std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"h_FF evaluations/s: in process vs over DDS (asymov-task-worker)"};
  std::string domain_file = std::string(ASYMOV_PROBLEMS_DIR) + "/ipc/logistics00/domain.pddl";
  std::string problem_file = std::string(ASYMOV_PROBLEMS_DIR) + "/ipc/logistics00/problogistics-8-0.pddl";
  std::size_t batch = 100;
  double seconds = 2;
  std::uint32_t domain_id = 220 + static_cast<std::uint32_t>(::getpid() % 10);
  app.add_option("--domain-file", domain_file);
  app.add_option("--problem-file", problem_file);
  app.add_option("--batch", batch)->check(CLI::Range(1, 10000));
  app.add_option("--seconds", seconds);
  app.add_option("--domain", domain_id);
  CLI11_PARSE(app, argc, argv);

  Diagnostics diagnostics;
  auto task = symbolic::loadTask(domain_file, problem_file, diagnostics);
  if (!task.isOk()) {
    std::fprintf(stderr, "%s\n", diagnostics.toString().c_str());
    return 30;
  }
  auto states = sampleStates(**task, batch);

  symbolic::FFHeuristic local(*task);
  double in_process = rate(seconds, batch, [&] {
    auto r = local.evaluateBatch(states);
    return r.size() == batch;
  });

  const std::string worker_id = "task-bench-" + std::to_string(::getpid());
  auto log = std::filesystem::temp_directory_path() / (worker_id + ".log");
  asymov::transport::testing::ChildProcess worker(
      TASK_WORKER_BIN, {"--id", worker_id, "--threads", "1", "--domain", std::to_string(domain_id)},
      log.string());
  if (!worker.waitForLog("READY " + worker_id, std::chrono::seconds(20))) {
    std::fprintf(stderr, "worker did not start:\n%s\n", worker.log().c_str());
    return 40;
  }
  transport::TransportOptions options;
  options.domain_id = domain_id;
  auto participant = transport::ParticipantFactory::create(options, "task-bench");
  if (!participant.isOk()) return 40;
  auto client = symbolic_rpc::TaskServiceClient::create(*participant, worker_id);
  if (!client.isOk() || !(*client)->waitForWorker(Deadline::in(std::chrono::seconds(20))).isOk()) return 40;
  auto info =
      (*client)->loadFiles("p", domain_file, problem_file, Deadline::in(std::chrono::seconds(30))).get();
  if (!info.isOk()) {
    std::fprintf(stderr, "%s\n", info.status().toString().c_str());
    return 30;
  }
  using symbolic_rpc::HeuristicKind;
  double over_dds = rate(seconds, batch, [&] {
    auto r = (*client)
                 ->evaluate("p", HeuristicKind::kFF, states, {}, Deadline::in(std::chrono::seconds(30)))
                 .get();
    return r.isOk() && r->size() == batch;
  });
  double single = rate(seconds, 1, [&] {
    auto r = (*client)
                 ->evaluate("p", HeuristicKind::kFF, std::span(states.data(), 1), {},
                            Deadline::in(std::chrono::seconds(30)))
                 .get();
    return r.isOk();
  });
  std::printf("problem %s: %zu facts, %zu actions, %zu bytes/state\n", problem_file.c_str(),
              (*task)->numFacts(), (*task)->numActions(), (*task)->bytesPerState());
  std::printf("%-34s %14s\n", "mode", "evaluations/s");
  std::printf("%-34s %14.0f\n", "in process (evaluateBatch)", in_process);
  std::printf("%-34s %14.0f\n", ("over DDS, batch of " + std::to_string(batch)).c_str(), over_dds);
  std::printf("%-34s %14.0f\n", "over DDS, 1 state per call", single);
  return (in_process > 0 && over_dds > 0 && single > 0) ? 0 : 50;
}
