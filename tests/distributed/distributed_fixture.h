// DistributedTest: the fixture of the multi-process tests. It spawns asymov-coordinator,
// asymov-roadmap-worker and `asymov plan --distributed` as children on a DDS domain of their own
// (40..79, by pid), with pid-unique ids, logs in a per-test folder, a status client per worker.
#pragma once

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "asymov/roadmap_rpc/roadmap_client.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/shm_cleanup.h"
#include "child_process.h"

namespace asymov::distributed_test {

using namespace std::chrono_literals;
using transport::testing::ChildProcess;
namespace fs = std::filesystem;

constexpr auto kStart = 30s;  // a process printing READY on a loaded machine
constexpr auto kPlan = 120s;  // a whole plan (B1 takes a few seconds)

class DistributedTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    tag_ = std::string(info->name()) + "-" + std::to_string(::getpid());
    domain_ = 40 + static_cast<std::uint32_t>(::getpid() % 40);
    dir_ = fs::temp_directory_path() / ("asymov_distributed_" + tag_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    clients_.clear();
    children_.clear();
    // Workers and coordinators killed with SIGKILL leave their shared memory behind.
    transport::cleanStaleSharedMemory();
    // ASYMOV_KEEP_TEST_LOGS=1 keeps the processes' logs of passing tests too (timing investigations).
    if (!HasFailure() && std::getenv("ASYMOV_KEEP_TEST_LOGS") == nullptr) fs::remove_all(dir_);
  }

  std::string id(const std::string& name) const { return name + "-" + std::to_string(::getpid()); }
  std::vector<std::string> domainFlags() const { return {"--domain", std::to_string(domain_)}; }

  ChildProcess& spawn(const std::string& bin, std::vector<std::string> args, const std::string& log) {
    children_.push_back(std::make_unique<ChildProcess>(bin, args, (dir_ / (log + ".log")).string()));
    EXPECT_GT(children_.back()->pid(), 0);
    return *children_.back();
  }
  ChildProcess& startWorker(const std::string& name, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"--id", id(name), "--threads", "2"};
    for (auto& a : domainFlags()) args.push_back(a);
    args.insert(args.end(), extra.begin(), extra.end());
    auto& child = spawn(ROADMAP_WORKER_BIN, args, name);
    EXPECT_TRUE(child.waitForLog("READY " + id(name), kStart)) << child.log();
    // The test's status client discovers the worker now, not mid-plan: under CI load that first
    // discovery took seconds, and a plan (3.2 s) could be over before waitForRoadmaps answered,
    // so the worker or coordinator was killed or stopped too late to test anything.
    auto s = status(name);
    EXPECT_TRUE(s.isOk()) << s.status().toString();
    return child;
  }
  ChildProcess& startCoordinator(const std::string& name, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"--id", id(name)};
    for (auto& a : domainFlags()) args.push_back(a);
    args.insert(args.end(), extra.begin(), extra.end());
    auto& child = spawn(COORDINATOR_BIN, args, name);
    EXPECT_TRUE(child.waitForLog("READY " + id(name), kStart)) << child.log();
    return child;
  }
  // `asymov plan PROBLEM... -o OUT [--distributed ...]`, started (not waited for).
  ChildProcess& startPlan(const std::string& name, const std::string& problem, bool distributed,
                          std::vector<std::string> extra = {}) {
    const std::string p = std::string(ASYMOV_PROBLEMS_DIR) + "/" + problem;
    std::vector<std::string> args{"plan", p + "/scene.yaml", p + "/domain.pddl", p + "/problem.pddl",
                                  "-o",   planPath(name),    "--seed",           "3"};
    if (distributed) {
      args.push_back("--distributed");
      for (auto& a : domainFlags()) args.push_back(a);
    }
    args.insert(args.end(), extra.begin(), extra.end());
    return spawn(ASYMOV_BIN, args, name);
  }
  int finish(ChildProcess& child) {
    EXPECT_TRUE(child.waitExit(kPlan)) << "did not exit in time:\n" << child.log();
    return child.exitCode().value_or(-1);
  }
  std::string planPath(const std::string& name) const { return (dir_ / (name + ".json")).string(); }
  nlohmann::json readPlan(const std::string& name) const {
    std::ifstream in(planPath(name));
    return nlohmann::json::parse(in, nullptr, false);
  }
  static std::vector<std::string> actions(const nlohmann::json& plan) {
    std::vector<std::string> out;
    if (plan.is_object() && plan.contains("actions")) {
      for (const auto& a : plan["actions"]) out.push_back(a.value("pddl", ""));
    }
    return out;
  }
  int validate(const std::string& name) {
    auto& child = spawn(ASYMOV_BIN, {"validate", planPath(name)}, name + "-validate");
    return finish(child);
  }
  // The embedded plan of the same problem and seed (the reference).
  std::vector<std::string> embeddedActions(const std::string& problem) {
    EXPECT_EQ(finish(startPlan("embedded", problem, false)), 0);
    return actions(readPlan("embedded"));
  }

  std::shared_ptr<transport::Participant> participant() {
    if (!participant_) {
      transport::TransportOptions options;
      options.domain_id = domain_;
      options.security_enclave = security_enclave_;
      auto p = transport::ParticipantFactory::create(options, "test-" + tag_);
      EXPECT_TRUE(p.isOk()) << p.status().toString();
      if (p.isOk()) participant_ = *p;
    }
    return participant_;
  }
  // The worker's status through a client of its own (kept for the whole test).
  StatusOr<roadmap_rpc::WorkerStatus> status(const std::string& name) {
    auto& client = clients_[name];
    if (!client) {
      auto created = roadmap_rpc::RoadmapClient::create(participant(), id(name));
      if (!created.isOk()) return created.status();
      client = std::move(*created);
    }
    if (Status st = client->waitForWorker(Deadline::in(kStart)); !st.isOk()) return st;
    return client->status(Deadline::in(kStart));
  }
  // Waits until the worker has served at least one roadmap.
  bool waitForRoadmaps(const std::string& name) {
    const auto until = std::chrono::steady_clock::now() + kPlan;
    while (std::chrono::steady_clock::now() < until) {
      auto s = status(name);
      if (s.isOk() && s->grow_requests > 0 && !s->roadmaps.empty()) return true;
      std::this_thread::sleep_for(50ms);
    }
    return false;
  }

  std::string tag_;
  std::uint32_t domain_ = 0;
  fs::path dir_;
  std::vector<std::unique_ptr<ChildProcess>> children_;
  std::shared_ptr<transport::Participant> participant_;
  std::string security_enclave_;  // the test's own participant's DDS Security enclave ("" = none)
  std::map<std::string, std::unique_ptr<roadmap_rpc::RoadmapClient>> clients_;
};

}  // namespace asymov::distributed_test
