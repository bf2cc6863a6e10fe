// Multi-process tests of asymov-task-worker: the real worker binary is started as a child process
// (its own domain id and a pid-unique worker id per test) and driven with TaskServiceClient. The
// worker must give exactly the library's h values, relaxed plans, helpful actions, applicable
// actions, successors and goal tests; bad PDDL is INVALID_ARGUMENT with file:line:col; a SIGKILLed
// worker is UNAVAILABLE long before the call's deadline.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "asymov/symbolic/heuristic.h"
#include "asymov/symbolic/task.h"
#include "asymov/symbolic_rpc/task_client.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/shm_cleanup.h"
#include "child_process.h"

namespace asymov::symbolic_rpc {
namespace {

using namespace std::chrono_literals;
using symbolic::GroundTask;
using symbolic::HeuristicResult;
using symbolic::State;
using transport::testing::ChildProcess;

constexpr auto kDiscovery = 20s;
constexpr auto kLong = 30s;

struct ProblemFiles {
  std::string name, domain, problem;
};

std::vector<ProblemFiles> problemFiles() {
  const std::string ipc = std::string(ASYMOV_PROBLEMS_DIR) + "/ipc";
  return {
      {"gripper01", ipc + "/gripper/domain.pddl", ipc + "/gripper/prob01.pddl"},
      {"logistics4", ipc + "/logistics00/domain.pddl", ipc + "/logistics00/problogistics-4-0.pddl"},
      {"briefcase1", ipc + "/briefcaseworld/domain.pddl", ipc + "/briefcaseworld/pfile1.pddl"},
      {"b1", std::string(ASYMOV_PROBLEMS_DIR) + "/b1/domain.pddl",
       std::string(ASYMOV_PROBLEMS_DIR) + "/b1/problem.pddl"},
      // Numeric fluents: the values travel after the fact bits of each state.
      {"zenotravel5", std::string(ASYMOV_PROBLEMS_DIR) + "/ipc-numeric/zenotravel/domain.pddl",
       std::string(ASYMOV_PROBLEMS_DIR) + "/ipc-numeric/zenotravel/pfile5.pddl"},
      {"b8", std::string(ASYMOV_PROBLEMS_DIR) + "/b8/domain.pddl",
       std::string(ASYMOV_PROBLEMS_DIR) + "/b8/problem.pddl"},
  };
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::shared_ptr<const GroundTask> loadLocal(const ProblemFiles& files) {
  Diagnostics diagnostics;
  auto task = symbolic::loadTask(files.domain, files.problem, diagnostics);
  EXPECT_TRUE(task.isOk()) << diagnostics.toString();
  return task.isOk() ? *task : nullptr;
}

// The initial state and states along random walks (fixed seed), without duplicates.
std::vector<State> sampleStates(const GroundTask& task, std::size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<State> states{task.initialState()};
  std::vector<symbolic::ActionId> applicable;
  for (int walk = 0; walk < 20 && states.size() < count; ++walk) {
    State s = task.initialState();
    for (int step = 0; step < 15 && states.size() < count; ++step) {
      task.applicable(s, applicable);
      if (applicable.empty()) break;
      s = task.successor(s, applicable[rng() % applicable.size()]);
      if (std::find(states.begin(), states.end(), s) == states.end()) states.push_back(s);
    }
  }
  return states;
}

std::unique_ptr<symbolic::RelaxedHeuristic> localHeuristic(std::shared_ptr<const GroundTask> task,
                                                           HeuristicKind kind) {
  switch (kind) {
    case HeuristicKind::kAdd:
      return std::make_unique<symbolic::HAddHeuristic>(std::move(task));
    case HeuristicKind::kMax:
      return std::make_unique<symbolic::HMaxHeuristic>(std::move(task));
    case HeuristicKind::kFF:
      break;
  }
  return std::make_unique<symbolic::FFHeuristic>(std::move(task));
}

void expectSameResults(const std::vector<HeuristicResult>& expected,
                       const std::vector<HeuristicResult>& actual, const std::string& what) {
  ASSERT_EQ(expected.size(), actual.size()) << what;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(expected[i].h, actual[i].h) << what << " state " << i;
    EXPECT_EQ(expected[i].dead_end, actual[i].dead_end) << what << " state " << i;
    EXPECT_EQ(expected[i].relaxed_plan, actual[i].relaxed_plan) << what << " state " << i;
    EXPECT_EQ(expected[i].helpful_actions, actual[i].helpful_actions) << what << " state " << i;
  }
}

class TaskWorkerDdsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    tag_ = std::string(info->name()) + "-" + std::to_string(::getpid());
    for (char& c : tag_)
      if (c == '/') c = '_';
    // Distinct per process (ctest runs each test in its own process); 200..231, apart from the
    // transport tests' 100..199.
    options_.domain_id = 200 + static_cast<std::uint32_t>(::getpid() % 32);
    log_dir_ = std::filesystem::temp_directory_path() / ("asymov_task_worker_" + tag_);
    std::filesystem::create_directories(log_dir_);
    worker_id_ = "task-test-" + std::to_string(::getpid());
  }
  void TearDown() override {
    if (!HasFailure()) std::filesystem::remove_all(log_dir_);
  }

  void startWorker() {
    worker_ = std::make_unique<ChildProcess>(
        TASK_WORKER_BIN,
        std::vector<std::string>{"--id", worker_id_, "--threads", "2", "--domain",
                                 std::to_string(options_.domain_id)},
        (log_dir_ / "worker.log").string());
    ASSERT_GT(worker_->pid(), 0);
    ASSERT_TRUE(worker_->waitForLog("READY " + worker_id_, kDiscovery)) << worker_->log();
    auto participant = transport::ParticipantFactory::create(options_, "test-" + tag_);
    ASSERT_TRUE(participant.isOk()) << participant.status().toString();
    participant_ = *participant;
    auto client = TaskServiceClient::create(participant_, worker_id_);
    ASSERT_TRUE(client.isOk()) << client.status().toString();
    client_ = std::move(*client);
    Status ready = client_->waitForWorker(Deadline::in(kDiscovery));
    ASSERT_TRUE(ready.isOk()) << ready.toString();
  }

  ProblemInfo loadRemote(const std::string& id, const ProblemFiles& files) {
    auto info = client_->loadFiles(id, files.domain, files.problem, Deadline::in(kLong)).get();
    EXPECT_TRUE(info.isOk()) << info.status().toString();
    return info.isOk() ? *info : ProblemInfo{};
  }

  // Worker and library agree on every heuristic and every symbolic query over `states`.
  void expectSameAsLibrary(const std::string& id, const std::shared_ptr<const GroundTask>& task,
                           const std::vector<State>& states) {
    for (HeuristicKind kind : {HeuristicKind::kFF, HeuristicKind::kAdd, HeuristicKind::kMax}) {
      auto local = localHeuristic(task, kind);
      auto expected = local->evaluateBatch(states);
      auto remote = client_->evaluate(id, kind, states, {}, Deadline::in(kLong)).get();
      ASSERT_TRUE(remote.isOk()) << remote.status().toString();
      expectSameResults(expected, *remote, id + " " + std::string(heuristicKindName(kind)));
    }
    std::vector<symbolic::ActionId> expected_actions;
    for (std::size_t i = 0; i < states.size(); i += 3) {
      task->applicable(states[i], expected_actions);
      auto actions = client_->applicable(id, states[i], Deadline::in(kLong)).get();
      ASSERT_TRUE(actions.isOk()) << actions.status().toString();
      EXPECT_EQ(*actions, expected_actions) << id << " state " << i;
      auto goal = client_->goal(id, states[i], Deadline::in(kLong)).get();
      ASSERT_TRUE(goal.isOk()) << goal.status().toString();
      EXPECT_EQ(*goal, task->isGoal(states[i]));
      if (!expected_actions.empty()) {
        symbolic::ActionId a = expected_actions.back();
        auto next = client_->successor(id, states[i], a, Deadline::in(kLong)).get();
        ASSERT_TRUE(next.isOk()) << next.status().toString();
        EXPECT_EQ(*next, task->successor(states[i], a)) << id << " state " << i << " action " << a;
      }
    }
  }

  std::string tag_;
  transport::TransportOptions options_;
  std::filesystem::path log_dir_;
  std::string worker_id_;
  std::unique_ptr<ChildProcess> worker_;
  std::shared_ptr<transport::Participant> participant_;
  std::unique_ptr<TaskServiceClient> client_;
};

TEST_F(TaskWorkerDdsTest, SameValuesAsLibraryOnIpcProblemsAndB1) {
  ASSERT_NO_FATAL_FAILURE(startWorker());
  for (const auto& files : problemFiles()) {
    SCOPED_TRACE(files.name);
    auto task = loadLocal(files);
    ASSERT_TRUE(task);
    ProblemInfo info = loadRemote(files.name, files);
    EXPECT_EQ(info.problem_id, files.name);
    EXPECT_EQ(info.num_facts, task->numFacts());
    EXPECT_EQ(info.num_actions, task->numActions());
    EXPECT_EQ(info.num_static_facts, task->staticFacts().size());
    EXPECT_EQ(info.initial_state, task->initialState());
    auto states = sampleStates(*task, 40, 7);
    EXPECT_GE(states.size(), 5u);  // briefcaseworld pfile1 has only a handful of reachable states
    expectSameAsLibrary(files.name, task, states);
    // A cost override (fixed seed) is applied the same way; +inf makes some actions unusable.
    std::mt19937 rng(11);
    std::vector<double> costs(task->numActions());
    for (auto& c : costs) c = (rng() % 10 == 0) ? symbolic::kInfinity : 1.0 + static_cast<double>(rng() % 5);
    symbolic::FFHeuristic local(task);
    auto expected = local.evaluateBatch(states, costs);
    auto remote = client_->evaluate(files.name, HeuristicKind::kFF, states, costs, Deadline::in(kLong)).get();
    ASSERT_TRUE(remote.isOk()) << remote.status().toString();
    expectSameResults(expected, *remote, files.name + " ff with cost override");
  }
}

TEST_F(TaskWorkerDdsTest, FactCostsMatchTheLibrary) {
  // The hybrid search prices blocking-fact subgoals by their relaxed cost in each evaluated state.
  ASSERT_NO_FATAL_FAILURE(startWorker());
  const auto files = problemFiles();
  for (const auto& f : files) {
    SCOPED_TRACE(f.name);
    auto task = loadLocal(f);
    ASSERT_TRUE(task);
    loadRemote(f.name, f);
    auto states = sampleStates(*task, 20, 5);
    std::vector<symbolic::FactId> facts;
    for (std::size_t i = 0; i < task->numFacts(); i += 3) facts.push_back(static_cast<symbolic::FactId>(i));
    std::vector<double> costs(task->numActions(), 2.0);
    auto remote =
        client_->evaluateWithFactCosts(f.name, HeuristicKind::kFF, states, costs, facts, Deadline::in(kLong))
            .get();
    ASSERT_TRUE(remote.isOk()) << remote.status().toString();
    ASSERT_EQ(remote->size(), states.size());
    symbolic::FFHeuristic local(task);
    for (std::size_t i = 0; i < states.size(); ++i) {
      EXPECT_EQ(local.value(states[i], costs), (*remote)[i].result.h) << "state " << i;
      ASSERT_EQ((*remote)[i].fact_costs.size(), facts.size());
      for (std::size_t k = 0; k < facts.size(); ++k) {
        EXPECT_EQ(local.factCost(facts[k]), (*remote)[i].fact_costs[k])
            << "state " << i << " fact " << facts[k];
      }
    }
    // A fact id out of range is a clear INVALID_ARGUMENT, not a crash.
    std::vector<symbolic::FactId> bad{static_cast<symbolic::FactId>(task->numFacts())};
    auto refused =
        client_->evaluateWithFactCosts(f.name, HeuristicKind::kFF, states, {}, bad, Deadline::in(kLong))
            .get();
    ASSERT_FALSE(refused.isOk());
    EXPECT_EQ(refused.status().code(), StatusCode::kInvalidArgument);
  }
}

TEST_F(TaskWorkerDdsTest, TwoProblemsLoadedAtOnce) {
  ASSERT_NO_FATAL_FAILURE(startWorker());
  auto files = problemFiles();
  auto gripper = loadLocal(files[0]);
  auto logistics = loadLocal(files[1]);
  ASSERT_TRUE(gripper && logistics);
  // Both loads in flight together.
  auto load_a = client_->loadFiles("a", files[0].domain, files[0].problem, Deadline::in(kLong));
  auto load_b = client_->loadFiles("b", files[1].domain, files[1].problem, Deadline::in(kLong));
  auto info_a = load_a.get();
  auto info_b = load_b.get();
  ASSERT_TRUE(info_a.isOk()) << info_a.status().toString();
  ASSERT_TRUE(info_b.isOk()) << info_b.status().toString();
  EXPECT_EQ(info_a->num_actions, gripper->numActions());
  EXPECT_EQ(info_b->num_actions, logistics->numActions());
  auto states_a = sampleStates(*gripper, 30, 3);
  auto states_b = sampleStates(*logistics, 30, 4);
  // Interleaved evaluations of both problems.
  auto eval_a = client_->evaluate("a", HeuristicKind::kFF, states_a, {}, Deadline::in(kLong));
  auto eval_b = client_->evaluate("b", HeuristicKind::kFF, states_b, {}, Deadline::in(kLong));
  client_->flush();
  auto ra = eval_a.get();
  auto rb = eval_b.get();
  ASSERT_TRUE(ra.isOk()) << ra.status().toString();
  ASSERT_TRUE(rb.isOk()) << rb.status().toString();
  symbolic::FFHeuristic ff_a(gripper), ff_b(logistics);
  expectSameResults(ff_a.evaluateBatch(states_a), *ra, "a");
  expectSameResults(ff_b.evaluateBatch(states_b), *rb, "b");
  // A state of the wrong size and an inapplicable successor are refused with clear statuses.
  auto wrong =
      client_->evaluate("a", HeuristicKind::kFF, std::vector<State>{State(4096)}, {}, Deadline::in(kLong))
          .get();
  EXPECT_EQ(wrong.status().code(), StatusCode::kInvalidArgument) << wrong.status().toString();
  EXPECT_NE(wrong.status().message().find("words"), std::string::npos) << wrong.status().toString();
  std::vector<symbolic::ActionId> applicable;
  gripper->applicable(gripper->initialState(), applicable);
  symbolic::ActionId inapplicable = -1;
  for (symbolic::ActionId a = 0; a < static_cast<symbolic::ActionId>(gripper->numActions()); ++a) {
    if (!gripper->isApplicable(gripper->initialState(), a)) {
      inapplicable = a;
      break;
    }
  }
  ASSERT_GE(inapplicable, 0);
  auto next = client_->successor("a", gripper->initialState(), inapplicable, Deadline::in(kLong)).get();
  EXPECT_EQ(next.status().code(), StatusCode::kFailedPrecondition) << next.status().toString();
  // Unloading one leaves the other.
  EXPECT_TRUE(client_->unload("a", Deadline::in(kLong)).get().isOk());
  auto gone = client_->evaluate("a", HeuristicKind::kFF, states_a, {}, Deadline::in(kLong)).get();
  EXPECT_EQ(gone.status().code(), StatusCode::kNotFound) << gone.status().toString();
  EXPECT_EQ(client_->unload("a", Deadline::in(kLong)).get().code(), StatusCode::kNotFound);
  auto still = client_->evaluate("b", HeuristicKind::kAdd, states_b, {}, Deadline::in(kLong)).get();
  ASSERT_TRUE(still.isOk()) << still.status().toString();
  symbolic::HAddHeuristic add_b(logistics);
  expectSameResults(add_b.evaluateBatch(states_b), *still, "b after unloading a");
}

TEST_F(TaskWorkerDdsTest, BadPddlGivesInvalidArgumentWithFileLine) {
  ASSERT_NO_FATAL_FAILURE(startWorker());
  const std::string domain = readFile(std::string(FIXTURES_DIR) + "/bad_domain.pddl");
  const std::string problem = readFile(std::string(ASYMOV_PROBLEMS_DIR) + "/ipc/gripper/prob01.pddl");
  ASSERT_FALSE(domain.empty());
  auto info =
      client_->load("bad", "bad_domain.pddl", domain, "prob01.pddl", problem, Deadline::in(kLong)).get();
  ASSERT_FALSE(info.isOk());
  EXPECT_EQ(info.status().code(), StatusCode::kInvalidArgument) << info.status().toString();
  // All errors of the file, each as file:line:col.
  EXPECT_NE(info.status().message().find("bad_domain.pddl:7:48: wrong arity for predicate 'at-robby'"),
            std::string::npos)
      << info.status().toString();
  EXPECT_NE(info.status().message().find("bad_domain.pddl:8:19: undefined predicate 'at-robbie'"),
            std::string::npos)
      << info.status().toString();
  // Unbalanced parentheses in the problem text.
  auto truncated = client_
                       ->load("bad2", "domain.pddl",
                              readFile(std::string(ASYMOV_PROBLEMS_DIR) + "/ipc/gripper/domain.pddl"),
                              "cut.pddl", problem.substr(0, problem.size() / 2), Deadline::in(kLong))
                       .get();
  EXPECT_EQ(truncated.status().code(), StatusCode::kInvalidArgument) << truncated.status().toString();
  EXPECT_NE(truncated.status().message().find("cut.pddl:"), std::string::npos)
      << truncated.status().toString();
  // Nothing was registered under the failed ids.
  auto none = client_->goal("bad", State(), Deadline::in(kLong)).get();
  EXPECT_EQ(none.status().code(), StatusCode::kNotFound) << none.status().toString();
}

TEST_F(TaskWorkerDdsTest, SigkilledWorkerGivesUnavailableBeforeDeadline) {
  ASSERT_NO_FATAL_FAILURE(startWorker());
  auto files = problemFiles();
  auto task = loadLocal(files[1]);
  ASSERT_TRUE(task);
  loadRemote("victim", files[1]);
  auto states = sampleStates(*task, 40, 5);
  auto before = client_->evaluate("victim", HeuristicKind::kFF, states, {}, Deadline::in(kLong)).get();
  ASSERT_TRUE(before.isOk()) << before.status().toString();
  worker_->signal(SIGKILL);
  ASSERT_TRUE(worker_->waitExit(10s));
  // A DEADLINE_EXCEEDED here would mean the loss went unnoticed until the 30 s deadline.
  auto after = client_->evaluate("victim", HeuristicKind::kFF, states, {}, Deadline::in(kLong)).get();
  EXPECT_EQ(after.status().code(), StatusCode::kUnavailable) << after.status().toString();
  auto applicable = client_->applicable("victim", task->initialState(), Deadline::in(kLong)).get();
  EXPECT_EQ(applicable.status().code(), StatusCode::kUnavailable) << applicable.status().toString();
  EXPECT_FALSE(client_->workerAvailable());
  transport::cleanStaleSharedMemory();
}

}  // namespace
}  // namespace asymov::symbolic_rpc
