// Distributed planning with real processes: asymov-coordinator, asymov-roadmap-worker × N and
// `asymov plan --distributed`, spawned as children on a DDS domain of their own (40..79, by pid).
// The plans are checked with `asymov validate` and against the embedded plan of the same seed.
// Faults: a worker SIGKILLed or SIGSTOPped mid-plan, a worker stuck in a request, a worker joining
// late, the coordinator killed mid-request, no worker / no coordinator at all. Every wait is for an
// event (a log line, an exit, a status) with a generous bound; no assertion on wall time.
#include <cstdio>

#include "distributed_fixture.h"

namespace asymov::distributed_test {
namespace {

// 1. Coordinator + 2 workers: a valid plan, the same actions as the embedded plan of the seed,
// roadmaps grown on both workers and the trajectories re-checked by them.
TEST_F(DistributedTest, TwoWorkersPlanB1LikeEmbedded) {
  const auto reference = embeddedActions("b1");
  ASSERT_FALSE(reference.empty());
  startWorker("w1");
  startWorker("w2");
  startCoordinator("c", {"--min-workers", "2"});
  auto& plan = startPlan("distributed", "b1", true);
  ASSERT_EQ(finish(plan), 0) << plan.log();
  EXPECT_EQ(validate("distributed"), 0);
  const auto doc = readPlan("distributed");
  EXPECT_EQ(actions(doc), reference);
  const auto& stats = doc["statistics"]["distributed"];
  EXPECT_EQ(stats["local_fallbacks"], 0);
  EXPECT_EQ(stats["roadmaps_by_worker"].size(), 2u) << stats.dump();
  EXPECT_GT(doc["statistics"]["remote_validation"]["valid"].get<int>(), 0);
  EXPECT_EQ(doc["statistics"]["remote_validation"]["invalid"], 0);
  // The client re-validated the coordinator's plan before writing it.
  EXPECT_TRUE(doc["statistics"]["client_validation"]["valid"].get<bool>()) << doc["statistics"].dump();
  EXPECT_GT(doc["statistics"]["client_validation"]["samples_checked"].get<int>(), 0);
  for (const auto* w : {"w1", "w2"}) {
    auto s = status(w);
    ASSERT_TRUE(s.isOk()) << s.status().toString();
    EXPECT_GT(s->grow_requests, 0u) << w;
    EXPECT_FALSE(s->roadmaps.empty()) << w;
  }
  // The improvement phase ran on the coordinator (default), and `--improve 0` travels with the
  // request: no restart, the same first plan.
  EXPECT_GT(doc["statistics"]["improvement"]["rounds"].get<int>(), 0) << doc["statistics"].dump();
  auto& off = startPlan("off", "b1", true, {"--improve", "0"});
  ASSERT_EQ(finish(off), 0) << off.log();
  const auto doc_off = readPlan("off");
  EXPECT_EQ(doc_off["statistics"]["improvement"]["rounds"], 0) << doc_off["statistics"].dump();
  EXPECT_EQ(doc_off["statistics"]["improvement"]["actions_before"],
            doc["statistics"]["improvement"]["actions_before"]);
}

// 1b. The symbolic half in its own process: the coordinator takes the FF values from a task worker
// (asymov-task-worker); the numbers are the same, so is the plan. With the task worker gone, the next
// request computes the heuristic in process, says so in its statistics, and plans the same.
TEST_F(DistributedTest, HeuristicFromTaskWorkerGivesTheSamePlan) {
  const auto reference = embeddedActions("b1");
  ASSERT_FALSE(reference.empty());
  std::vector<std::string> args{"--id", id("task")};
  for (auto& a : domainFlags()) args.push_back(a);
  auto& task = spawn(TASK_WORKER_BIN, args, "task");
  ASSERT_TRUE(task.waitForLog("READY " + id("task"), kStart)) << task.log();
  startWorker("w1");
  startCoordinator("c", {"--min-workers", "1", "--task-worker", "any"});
  auto& plan = startPlan("distributed", "b1", true);
  ASSERT_EQ(finish(plan), 0) << plan.log();
  EXPECT_EQ(validate("distributed"), 0);
  const auto doc = readPlan("distributed");
  EXPECT_EQ(actions(doc), reference);
  const std::string heuristic = doc["statistics"].value("heuristic", "");
  EXPECT_EQ(heuristic.rfind("task worker " + id("task"), 0), 0u) << heuristic;
  EXPECT_EQ(heuristic.find("fell back"), std::string::npos) << heuristic;
  // The worker answered the evaluations (its count is in the description), an expansion's
  // successors in one round trip.
  EXPECT_EQ(heuristic.find("(0 evaluations"), std::string::npos) << heuristic;
  unsigned long evaluations = 0, calls = 0;
  const auto open = heuristic.find('(');
  ASSERT_NE(open, std::string::npos) << heuristic;
  ASSERT_EQ(std::sscanf(heuristic.c_str() + open, "(%lu evaluations in %lu calls", &evaluations, &calls), 2)
      << heuristic;
  EXPECT_LT(calls * 2, evaluations) << heuristic;

  // Without the task worker: a second request falls back to in process and says so.
  task.signal(SIGKILL);
  ASSERT_TRUE(task.waitExit(kStart));
  transport::cleanStaleSharedMemory();  // as after every SIGKILL on a host (docs/transport.md)
  auto& again = startPlan("again", "b1", true);
  ASSERT_EQ(finish(again), 0) << again.log();
  const auto doc2 = readPlan("again");
  EXPECT_EQ(actions(doc2), reference);
  EXPECT_EQ(doc2["statistics"].value("heuristic", ""), "in process");
}

// 2. A worker SIGKILLed once it has roadmaps: its requests are re-sent, the plan stays the same.
TEST_F(DistributedTest, WorkerKilledMidPlan) {
  const auto reference = embeddedActions("b1");
  auto& w1 = startWorker("w1", {"--grow-delay-ms", "700"});
  startWorker("w2", {"--grow-delay-ms", "700"});
  startCoordinator("c", {"--min-workers", "2"});
  auto& plan = startPlan("distributed", "b1", true);
  ASSERT_TRUE(waitForRoadmaps("w1"));
  w1.signal(SIGKILL);
  ASSERT_EQ(finish(plan), 0) << plan.log();
  EXPECT_EQ(validate("distributed"), 0);
  const auto doc = readPlan("distributed");
  EXPECT_EQ(actions(doc), reference);
  const auto& stats = doc["statistics"]["distributed"];
  const auto& dropped = stats["pool_since_start"]["dropped_workers"];
  ASSERT_EQ(dropped.size(), 1u) << stats.dump();
  EXPECT_EQ(dropped[0]["worker"], id("w1"));
  // Re-sent requests, or roadmaps moved to w2 with their snapshot.
  const int moved = stats["sources"].value("snapshot", 0);
  EXPECT_GE(stats["resent_requests"].get<int>() + moved, 1) << stats.dump();
}

// 2b. A scene that reads an OctoMap file (B7): the client sends the file with the scene, the
// coordinator and the worker write it beside their copies; the plan is the embedded one.
TEST_F(DistributedTest, SceneFilesTravelWithTheScene) {
  const auto reference = embeddedActions("b7");
  startWorker("w1");
  startCoordinator("c", {"--min-workers", "1"});
  auto& plan = startPlan("octomap", "b7", true);
  ASSERT_EQ(finish(plan), 0) << plan.log();
  EXPECT_EQ(validate("octomap"), 0);
  EXPECT_EQ(actions(readPlan("octomap")), reference);
}

// 2c. The coordinator paused mid-request past its lease: the client sees it lost and waits for it;
// the coordinator, resumed, restarts its participant (its peers dropped it) and the client sends the
// request again to it; the plan is the embedded one.
TEST_F(DistributedTest, ClientSendsAgainAfterItsCoordinatorPaused) {
  const auto reference = embeddedActions("b1");
  startWorker("w1", {"--grow-delay-ms", "700"});
  auto& coordinator = startCoordinator("c", {"--min-workers", "1"});
  auto& plan = startPlan("paused", "b1", true);
  ASSERT_TRUE(coordinator.waitForLog("request ", kPlan)) << coordinator.log();
  coordinator.signal(SIGSTOP);
  ASSERT_TRUE(plan.waitForLog("sending the request again", kStart)) << plan.log();
  // The client drops a participant 1.5-2 s after it stopped; pause it surely past the 1.5 s at which
  // the coordinator restarts.
  std::this_thread::sleep_for(500ms);
  coordinator.signal(SIGCONT);
  ASSERT_EQ(finish(plan), 0) << plan.log() << "\n--- coordinator:\n" << coordinator.log();
  EXPECT_TRUE(coordinator.waitForLog("serving again after the pause", kStart)) << coordinator.log();
  EXPECT_EQ(validate("paused"), 0);
  EXPECT_EQ(actions(readPlan("paused")), reference);
}

// 3a. A worker SIGSTOPped (hung process) mid-plan: dropped, the plan still comes out the same; resumed,
// it restarts its participant and is re-admitted.
// w2's growth is slow enough that the plan outlasts the 3 s worker timeout after the stop (with
// 700 ms, B1 was planned in 3.1 s once the geometry got faster, before the drop was noticed).
TEST_F(DistributedTest, WorkerStoppedMidPlan) {
  const auto reference = embeddedActions("b1");
  auto& w1 = startWorker("w1", {"--grow-delay-ms", "700"});
  startWorker("w2", {"--grow-delay-ms", "1500"});
  auto& coordinator = startCoordinator("c", {"--min-workers", "2", "--worker-timeout", "3"});
  auto& plan = startPlan("distributed", "b1", true);
  ASSERT_TRUE(waitForRoadmaps("w1"));
  w1.signal(SIGSTOP);
  const int rc = finish(plan);
  w1.signal(SIGCONT);
  ASSERT_EQ(rc, 0) << plan.log();
  EXPECT_EQ(validate("distributed"), 0);
  const auto doc = readPlan("distributed");
  EXPECT_EQ(actions(doc), reference);
  const auto& dropped = doc["statistics"]["distributed"]["pool_since_start"]["dropped_workers"];
  ASSERT_GE(dropped.size(), 1u) << doc["statistics"].dump();
  EXPECT_EQ(dropped[0]["worker"], id("w1"));
  // Resumed after more than its lease, w1 starts a fresh participant (its peers had dropped it), answers
  // its probe and is re-admitted: the next request has both workers again.
  ASSERT_TRUE(w1.waitForLog("restarting its DDS participant", kStart)) << w1.log();
  ASSERT_TRUE(coordinator.waitForLog(id("w1") + " answers again: re-admitted", kStart))
      << coordinator.log() << "\n--- w1:\n"
      << w1.log();
  auto& again = startPlan("again", "b1", true);
  ASSERT_EQ(finish(again), 0) << again.log();
  const auto doc2 = readPlan("again");
  EXPECT_EQ(actions(doc2), reference);
  const auto& pool = doc2["statistics"]["distributed"]["pool_since_start"];
  ASSERT_GE(pool["readmitted_workers"].size(), 1u) << pool.dump();
  EXPECT_EQ(pool["readmitted_workers"][0]["worker"], id("w1"));
  EXPECT_FALSE(doc2["statistics"]["distributed"].contains("team")) << doc2["statistics"].dump();
}

// 3b. A worker alive but stuck in its requests (DDS liveliness fine): detected by the attempt
// deadline, its requests re-sent to the other worker.
TEST_F(DistributedTest, StuckWorkerDetectedByDeadline) {
  const auto reference = embeddedActions("b1");
  startWorker("stuck", {"--grow-delay-ms", "600000"});
  startWorker("w2");
  startCoordinator("c", {"--min-workers", "2", "--worker-timeout", "2"});
  auto& plan = startPlan("distributed", "b1", true);
  ASSERT_EQ(finish(plan), 0) << plan.log();
  const auto doc = readPlan("distributed");
  EXPECT_EQ(actions(doc), reference);
  const auto& stats = doc["statistics"]["distributed"];
  // The stuck worker may answer its probe (it has a free thread), be re-admitted on probation and
  // dropped again: every drop is of the stuck worker, for its silence.
  const auto& dropped = stats["pool_since_start"]["dropped_workers"];
  ASSERT_GE(dropped.size(), 1u) << stats.dump();
  for (const auto& d : dropped) {
    EXPECT_EQ(d["worker"], id("stuck"));
    EXPECT_NE(d["reason"].get<std::string>().find("no answer within"), std::string::npos);
  }
  EXPECT_GE(stats["resent_requests"].get<int>(), 1);
}

// 4. A worker started after the coordinator receives work.
TEST_F(DistributedTest, LateWorkerReceivesWork) {
  startWorker("w1");
  auto& coordinator = startCoordinator("c", {"--min-workers", "1"});
  startWorker("late");
  ASSERT_TRUE(coordinator.waitForLog("roadmap worker " + id("late") + " joined", kStart))
      << coordinator.log();
  auto& plan = startPlan("distributed", "b1", true);
  ASSERT_EQ(finish(plan), 0) << plan.log();
  auto s = status("late");
  ASSERT_TRUE(s.isOk()) << s.status().toString();
  EXPECT_GT(s->grow_requests, 0u);
  EXPECT_FALSE(s->roadmaps.empty());
}

// 5. The coordinator killed mid-request: the client fails with exit 40 and says so; a new
// coordinator plans with the same workers, which serve the roadmaps they already have.
TEST_F(DistributedTest, CoordinatorKilledThenReplaced) {
  // Slow workers: the plan is still running when the coordinator dies.
  startWorker("w1", {"--grow-delay-ms", "1000"});
  startWorker("w2", {"--grow-delay-ms", "1000"});
  auto& first = startCoordinator("c1", {"--min-workers", "2"});
  auto& plan = startPlan("lost", "b1", true);
  ASSERT_TRUE(waitForRoadmaps("w1"));
  first.signal(SIGKILL);
  EXPECT_EQ(finish(plan), 40) << plan.log();
  EXPECT_NE(plan.log().find("was lost during the request"), std::string::npos) << plan.log();
  std::uint64_t before = 0;
  for (const auto* w : {"w1", "w2"}) {
    auto s = status(w);
    ASSERT_TRUE(s.isOk()) << w << ": " << s.status().toString();
    before += s->grow_reused;
  }
  // Discovery after the SIGKILL is slow at times (c1's shared-memory ports linger until the
  // participants' leases expire): the client's discovery of c2 took over 10 s in one CI run, c2's
  // discovery of the second worker over 10 s in another. What is tested here is the plan from the
  // replacement, not that start-up time, so both wait longer.
  // What an operator does after a SIGKILL (docs/transport.md): remove the killed process's
  // shared-memory files. Without it c2 once discovered no worker in 40 s (a CI run: c2 printed READY
  // and saw no presence sample) — a new participant can take the killed one's port, which the
  // workers had marked inoperative.
  transport::cleanStaleSharedMemory();
  startCoordinator("c2", {"--min-workers", "2", "--worker-wait", "40"});
  auto& again = startPlan("again", "b1", true, {"--coordinator", id("c2"), "--wait-coordinator", "40"});
  ASSERT_EQ(finish(again), 0) << again.log();
  EXPECT_EQ(validate("again"), 0);
  std::uint64_t reused = 0;
  for (const auto* w : {"w1", "w2"}) {
    auto s = status(w);
    ASSERT_TRUE(s.isOk());
    reused += s->grow_reused;
  }
  EXPECT_GT(reused, before) << "the workers regrew every roadmap instead of serving the ones they kept";
  const auto doc = readPlan("again");
  EXPECT_GE(doc["statistics"]["distributed"]["sources"].value("memory", 0), 1) << doc["statistics"].dump();
}

// A worker restarted with the same --roadmap-dir serves the roadmaps it persisted from its files
// (no regrowth), and the plan is the same.
TEST_F(DistributedTest, RestartedWorkerReloadsPersistedRoadmaps) {
  const std::string dir = (dir_ / "roadmaps").string();
  auto& w1 = startWorker("w1", {"--roadmap-dir", dir});
  startCoordinator("c", {"--min-workers", "1"});
  ASSERT_EQ(finish(startPlan("first", "b1", true)), 0);
  w1.signal(SIGTERM);
  ASSERT_TRUE(w1.waitExit(kStart));
  EXPECT_FALSE(fs::is_empty(dir));
  startWorker("w1b", {"--roadmap-dir", dir});
  auto& again = startPlan("again", "b1", true);
  ASSERT_EQ(finish(again), 0) << again.log();
  const auto doc = readPlan("again");
  EXPECT_EQ(actions(doc), actions(readPlan("first")));
  const auto& sources = doc["statistics"]["distributed"]["sources"];
  EXPECT_GE(sources.value("file", 0), 1) << sources.dump();
  EXPECT_EQ(sources.value("grown", 0), 0) << sources.dump();
  auto s = status("w1b");
  ASSERT_TRUE(s.isOk()) << s.status().toString();
  EXPECT_GT(s->grow_loaded, 0u);
}

// SIGTERM to a coordinator mid-request: the request gets an UNAVAILABLE result (exit 40, says so),
// the coordinator exits 0.
TEST_F(DistributedTest, CoordinatorSigtermAnswersTheRunningRequest) {
  startWorker("w1", {"--grow-delay-ms", "3000"});  // the plan takes >= 9 s
  auto& coordinator = startCoordinator("c", {"--min-workers", "1"});
  auto& plan = startPlan("stopped", "b1", true);
  ASSERT_TRUE(coordinator.waitForLog("request ", kPlan)) << coordinator.log();
  std::this_thread::sleep_for(500ms);
  coordinator.signal(SIGTERM);
  EXPECT_EQ(finish(plan), 40) << plan.log();
  EXPECT_NE(plan.log().find("shut down"), std::string::npos) << plan.log();
  ASSERT_TRUE(coordinator.waitExit(kStart)) << coordinator.log();
  EXPECT_EQ(coordinator.exitCode(), 0) << coordinator.log();
}

// 6a. No coordinator: `asymov plan --distributed` gives up with exit 40 and says why.
// A client interrupted mid-request (Ctrl-C) cancels its request and leaves DDS cleanly (exit 130);
// the next client plans. Killed by the default SIGINT action instead, it left its shared-memory
// port to the coordinator marked inoperative, and the next client to take the same port number
// found no coordinator (exit 40). A client whose stderr is a closed pipe goes on likewise.
TEST_F(DistributedTest, InterruptedClientCancelsItsRequestAndTheNextClientPlans) {
  startWorker("w1");
  auto& coordinator = startCoordinator("c", {"--min-workers", "1"});
  auto& interrupted = startPlan("interrupted", "b1", true);
  ASSERT_TRUE(interrupted.waitForLog("; sent to coordinator", kStart)) << interrupted.log();
  interrupted.signal(SIGINT);
  ASSERT_EQ(finish(interrupted), 130) << interrupted.log();
  EXPECT_NE(interrupted.log().find("interrupted: the request was cancelled"), std::string::npos)
      << interrupted.log();
  EXPECT_TRUE(coordinator.waitForLog("search cancelled", kStart)) << coordinator.log();
  for (const char* name : {"next", "after"}) {
    auto& next = startPlan(name, "b1", true, {"--wait-coordinator", "10"});
    ASSERT_EQ(finish(next), 0) << next.log();
    EXPECT_EQ(validate(name), 0);
  }
}

TEST_F(DistributedTest, NoCoordinatorFailsClearly) {
  auto& plan = startPlan("none", "b5", true, {"--wait-coordinator", "2"});
  EXPECT_EQ(finish(plan), 40);
  EXPECT_NE(plan.log().find("no asymov coordinator answered within"), std::string::npos) << plan.log();
}

// 6b. A coordinator but no roadmap worker: after --worker-wait the request is planned with roadmaps
// grown in the coordinator, and the statistics say so.
TEST_F(DistributedTest, NoWorkerPlansInTheCoordinatorAndSaysSo) {
  startCoordinator("c", {"--min-workers", "1", "--worker-wait", "2"});
  auto& plan = startPlan("none", "b5", true);
  ASSERT_EQ(finish(plan), 0) << plan.log();
  EXPECT_EQ(validate("none"), 0);
  const auto doc = readPlan("none");
  const auto& team = doc["statistics"]["distributed"]["team"];
  EXPECT_EQ(team["usable_workers"], 0) << doc["statistics"].dump();
  EXPECT_EQ(team["min_workers"], 1);
  EXPECT_NE(team["roadmaps"].get<std::string>().find("grown in the coordinator"), std::string::npos);
}

// The coordinator with --embedded-roadmaps needs no worker and gives the embedded plan (B5).
TEST_F(DistributedTest, EmbeddedRoadmapsCoordinator) {
  const auto reference = embeddedActions("b5");
  startCoordinator("c", {"--embedded-roadmaps"});
  auto& plan = startPlan("distributed", "b5", true);
  ASSERT_EQ(finish(plan), 0) << plan.log();
  EXPECT_EQ(actions(readPlan("distributed")), reference);
}

// Bad input travels back with the client's file names and exit 30.
TEST_F(DistributedTest, InputErrorNamesTheClientsFile) {
  const fs::path bad = dir_ / "bad";
  fs::create_directories(bad);
  fs::copy_file(std::string(ASYMOV_PROBLEMS_DIR) + "/b5/scene.yaml", bad / "scene.yaml");
  fs::copy_file(std::string(ASYMOV_PROBLEMS_DIR) + "/b5/domain.pddl", bad / "domain.pddl");
  std::ofstream(bad / "problem.pddl") << "(define (problem p) (:domain\n";
  startCoordinator("c", {"--embedded-roadmaps"});
  auto& plan = spawn(
      ASYMOV_BIN,
      {"plan", (bad / "scene.yaml").string(), (bad / "domain.pddl").string(), (bad / "problem.pddl").string(),
       "-o", planPath("bad"), "--distributed", "--domain", std::to_string(domain_)},
      "bad");
  EXPECT_EQ(finish(plan), 30) << plan.log();
  EXPECT_NE(plan.log().find("problem.pddl:"), std::string::npos) << plan.log();
  EXPECT_EQ(plan.log().find("asymov-coordinator-"), std::string::npos) << plan.log();
}

// Issue 17: poisonous requests (a goal nested 10,000 `(not` deep, a wall 1e155 thick) once crashed
// the shared coordinator (stack overflow, FCL); now each gets an input-error reply naming the
// client's file, and the same coordinator process then plans a valid request.
TEST_F(DistributedTest, PoisonousRequestsLeaveTheCoordinatorServing) {
  const fs::path bad = dir_ / "bad";
  fs::create_directories(bad);
  const std::string b5 = std::string(ASYMOV_PROBLEMS_DIR) + "/b5/";
  auto readText = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  std::string problem = readText(b5 + "problem.pddl");
  const std::string goal = "(on box1 p_goal_box1)";
  std::string nots, closing;
  for (int i = 0; i < 10000; ++i) {
    nots += "(not ";
    closing += ")";
  }
  problem.replace(problem.find("(:goal " + goal), 7 + goal.size(), "(:goal " + nots + goal + closing);
  std::ofstream(bad / "deep-problem.pddl") << problem;
  std::string scene = readText(b5 + "scene.yaml");
  scene.replace(scene.find("wall_thickness: 0.2"), 19, "wall_thickness: 1e155");
  std::ofstream(bad / "huge-wall.yaml") << scene;

  auto& coordinator = startCoordinator("c", {"--embedded-roadmaps"});
  auto request = [&](const std::string& name, const std::string& scene_file,
                     const std::string& problem_file) {
    auto& plan = spawn(ASYMOV_BIN,
                       {"plan", scene_file, b5 + "domain.pddl", problem_file, "-o", planPath(name),
                        "--distributed", "--domain", std::to_string(domain_), "--quiet"},
                       name);
    const int code = finish(plan);  // before reading the log (argument order is unspecified)
    return std::make_pair(code, plan.log());
  };
  auto [deep_code, deep_log] = request("deep", b5 + "scene.yaml", (bad / "deep-problem.pddl").string());
  EXPECT_EQ(deep_code, 30) << deep_log.substr(0, 600);
  EXPECT_NE(deep_log.find("deep-problem.pddl:"), std::string::npos) << deep_log.substr(0, 600);
  EXPECT_NE(deep_log.find("expressions nest deeper than 512 levels"), std::string::npos)
      << deep_log.substr(0, 600);
  auto [wall_code, wall_log] = request("wall", (bad / "huge-wall.yaml").string(), b5 + "problem.pddl");
  EXPECT_EQ(wall_code, 30) << wall_log;
  EXPECT_NE(wall_log.find("huge-wall.yaml:7:"), std::string::npos) << wall_log;
  EXPECT_NE(wall_log.find("wall_thickness must be a finite number within ±1e6"), std::string::npos)
      << wall_log;
  // The very same coordinator process answers a valid request.
  EXPECT_FALSE(coordinator.waitExit(std::chrono::milliseconds(10))) << coordinator.log();
  auto [ok_code, ok_log] = request("valid", b5 + "scene.yaml", b5 + "problem.pddl");
  ASSERT_EQ(ok_code, 0) << ok_log << "\ncoordinator:\n" << coordinator.log();
  EXPECT_EQ(validate("valid"), 0);
  EXPECT_FALSE(coordinator.waitExit(std::chrono::milliseconds(10))) << coordinator.log();
}

// asymov-coordinator --ros2 against a ROS 2 node of another DDS vendor (tests/ros2_interop's Cyclone
// DDS program): a broken request answered with exit 30, then a plan with its path and markers.
TEST_F(DistributedTest, Ros2NodeGetsItsPlanFromTheCoordinator) {
  if (!fs::exists(CYCLONE_ROS2_NODE))
    GTEST_SKIP() << CYCLONE_ROS2_NODE << " not built (Cyclone DDS missing?)";
  startCoordinator("c", {"--ros2", "--embedded-roadmaps", "--transport", "udp-only"});
  ::unsetenv("CYCLONEDDS_URI");
  auto& node = spawn(CYCLONE_ROS2_NODE,
                     {std::to_string(domain_), std::string(ASYMOV_PROBLEMS_DIR) + "/b5", "f1", "90"}, "node");
  EXPECT_EQ(finish(node), 0) << node.log();
  EXPECT_NE(node.log().find("broken request -> exit 30"), std::string::npos) << node.log();
}

}  // namespace
}  // namespace asymov::distributed_test
