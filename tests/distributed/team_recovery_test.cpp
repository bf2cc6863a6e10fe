// The team after a fault (issue #20): the request after a worker's death, restart or stall, or the
// coordinator's own pause, is planned normally; a request whose client dies is cancelled; a second
// coordinator on an id in use is refused; a discovery client waits for its server before READY.
// Real processes, event-driven waits, no timing asserts.
#include "distributed_fixture.h"

namespace asymov::distributed_test {
namespace {

// A worker SIGKILLed between requests: the next request is planned with the worker that is left
// (said in the statistics), and once the worker is restarted under the same id it is used again.
TEST_F(DistributedTest, KilledWorkerThenRestartedUnderItsIdServesAgain) {
  const auto reference = embeddedActions("b5");
  auto& w1 = startWorker("w1");
  startWorker("w2");
  auto& coordinator = startCoordinator("c", {"--min-workers", "2"});
  ASSERT_EQ(finish(startPlan("first", "b5", true)), 0);

  w1.signal(SIGKILL);
  ASSERT_TRUE(w1.waitExit(kStart));
  // As after every SIGKILL on a host (docs/transport.md): without it the next client process once
  // found no coordinator in 10 s (CI): a new participant can take the killed one's shared-memory
  // port, which its peers had marked inoperative.
  transport::cleanStaleSharedMemory();
  // The coordinator learns of the death from DDS (its client of w1 unmatches or loses liveliness); a
  // request sent before that still counts w1 as usable (CI once sent it first).
  ASSERT_TRUE(coordinator.waitForLog("server '" + id("w1") + "' lost", kStart)) << coordinator.log();
  auto& second = startPlan("second", "b5", true);
  ASSERT_EQ(finish(second), 0) << second.log() << coordinator.log();
  EXPECT_EQ(validate("second"), 0);
  const auto doc = readPlan("second");
  EXPECT_EQ(actions(doc), reference);
  ASSERT_TRUE(doc["statistics"]["distributed"].contains("team")) << doc["statistics"].dump();
  const auto& team = doc["statistics"]["distributed"]["team"];
  EXPECT_EQ(team["usable_workers"], 1) << doc["statistics"].dump();
  EXPECT_EQ(team["min_workers"], 2);

  clients_.erase("w1");  // the status client of the dead process
  startWorker("w1");     // the same id, a new process
  auto& third = startPlan("third", "b5", true);
  ASSERT_EQ(finish(third), 0) << third.log();
  const auto doc3 = readPlan("third");
  EXPECT_EQ(actions(doc3), reference);
  EXPECT_FALSE(doc3["statistics"]["distributed"].contains("team")) << doc3["statistics"].dump();
  const auto& pool = doc3["statistics"]["distributed"]["pool_since_start"];
  ASSERT_TRUE(pool.contains("workers") && pool["workers"].contains(id("w1"))) << pool.dump();
  EXPECT_FALSE(pool["workers"][id("w1")]["dropped"].get<bool>()) << pool.dump();
}

// The coordinator SIGSTOPped mid-plan for 4 s (longer than the worker timeout and the participant
// lease), then resumed: it restarts its participant (Fast DDS left such a participant half-matched,
// over SHM and UDP alike: re-sent grows and probes were never answered), blames none of its healthy
// workers, and the next request is planned with both, over the default shm+udp transport. (The
// paused request may be lost or sent again: its client saw the coordinator lost.)
TEST_F(DistributedTest, PausedCoordinatorKeepsItsWorkers) {
  const auto reference = embeddedActions("b1");
  startWorker("w1", {"--grow-delay-ms", "500"});
  startWorker("w2", {"--grow-delay-ms", "500"});
  auto& coordinator = startCoordinator("c", {"--min-workers", "2", "--worker-timeout", "2"});
  auto& plan = startPlan("paused", "b1", true);
  ASSERT_TRUE(waitForRoadmaps("w1"));
  coordinator.signal(SIGSTOP);
  std::this_thread::sleep_for(4s);  // the pause itself (longer than --worker-timeout)
  coordinator.signal(SIGCONT);
  const int paused_rc = finish(plan);
  EXPECT_TRUE(paused_rc == 0 || paused_rc == 40) << plan.log();
  EXPECT_TRUE(coordinator.waitForLog("serving again after the pause", kStart)) << coordinator.log();
  auto& next = startPlan("next", "b1", true);
  ASSERT_EQ(finish(next), 0) << next.log() << coordinator.log();
  EXPECT_EQ(validate("next"), 0);
  const auto doc = readPlan("next");
  EXPECT_EQ(actions(doc), reference);
  ASSERT_TRUE(doc["statistics"]["distributed"].contains("pool_since_start")) << doc["statistics"].dump();
  EXPECT_FALSE(doc["statistics"]["distributed"].contains("team")) << doc["statistics"].dump();
  const auto& pool = doc["statistics"]["distributed"]["pool_since_start"];
  EXPECT_EQ(pool["dropped_workers"].size(), 0u) << pool.dump();
  ASSERT_TRUE(pool.contains("workers")) << pool.dump();
  EXPECT_TRUE(pool["workers"].contains(id("w1")) && pool["workers"].contains(id("w2"))) << pool.dump();
}

// The client of a running request SIGKILLed: the coordinator cancels the request within seconds
// (its request writer's liveliness is lost) and the next client is served at once.
TEST_F(DistributedTest, RequestEndsWithItsClient) {
  startWorker("w1", {"--grow-delay-ms", "3000"});  // the plan takes >= 9 s
  auto& coordinator = startCoordinator("c", {"--min-workers", "1"});
  auto& doomed = startPlan("doomed", "b1", true);
  ASSERT_TRUE(coordinator.waitForLog("request ", kPlan)) << coordinator.log();
  doomed.signal(SIGKILL);
  ASSERT_TRUE(doomed.waitExit(kStart));
  transport::cleanStaleSharedMemory();  // as after every SIGKILL (see KilledWorkerThen...)
  ASSERT_TRUE(coordinator.waitForLog("is gone; its request", kStart)) << coordinator.log();
  ASSERT_TRUE(coordinator.waitForLog("done: exit", kPlan)) << coordinator.log();
  auto& next = startPlan("next", "b5", true);
  ASSERT_EQ(finish(next), 0) << next.log() << coordinator.log();
  EXPECT_EQ(validate("next"), 0);
}

// Two coordinators on one id would both answer every request: the second is refused at start-up.
TEST_F(DistributedTest, DuplicateCoordinatorIdIsRefused) {
  startCoordinator("c", {"--embedded-roadmaps"});
  std::vector<std::string> args{"--id", id("c"), "--embedded-roadmaps"};
  for (auto& a : domainFlags()) args.push_back(a);
  auto& twin = spawn(COORDINATOR_BIN, args, "twin");
  EXPECT_EQ(finish(twin), 30) << twin.log();
  EXPECT_NE(twin.log().find("is already used on domain"), std::string::npos) << twin.log();
  EXPECT_EQ(twin.log().find("READY"), std::string::npos) << twin.log();
  // The first one still serves.
  auto& plan = startPlan("served", "b5", true);
  EXPECT_EQ(finish(plan), 0) << plan.log();
}

// A discovery client whose server is not there says so and keeps trying instead of claiming READY;
// it is READY once the server starts.
TEST_F(DistributedTest, DiscoveryClientWaitsForItsServer) {
  const int port = 20000 + (::getpid() + 77) % 20000;
  const std::string address = "127.0.0.1:" + std::to_string(port);
  std::vector<std::string> args{"--id", id("w"), "--transport", "discovery-client", "--discovery-server",
                                address};
  auto& worker = spawn(ROADMAP_WORKER_BIN, args, "w");
  ASSERT_TRUE(worker.waitForLog("discovery server " + address + " not reachable yet", kStart))
      << worker.log();
  EXPECT_EQ(worker.log().find("READY"), std::string::npos) << worker.log();
  spawn(FAST_DISCOVERY_SERVER, {"-i", "0", "-l", "127.0.0.1", "-p", std::to_string(port)}, "server");
  EXPECT_TRUE(worker.waitForLog("READY " + id("w"), kStart)) << worker.log();
}

}  // namespace
}  // namespace asymov::distributed_test
