// DDS Security with real processes: a keystore made by deploy/security/make-ca.sh, a team
// (asymov-coordinator, two asymov-roadmap-workers, asymov-task-worker, `asymov plan --distributed`)
// that plans B1 with authentication, access control and encryption on, and the ways in that must
// stay shut: a participant without certificates, an identity with a worker's permissions sending a
// plan request, a tampered permissions file, an expired certificate.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <fstream>

#include "../distributed/distributed_fixture.h"
#include "asymov/core/exit_codes.h"
#include "asymov/idl/envelopePubSubTypes.h"
#include "asymov/idl/plan_servicePubSubTypes.h"
#include "asymov/idl/presencePubSubTypes.h"
#include "asymov/transport/presence.h"
#include "asymov/transport/subscriber.h"

namespace asymov::distributed_test {
namespace {

// One keystore for the whole suite (make-ca.sh takes ~1 s per identity).
class SecurityTest : public DistributedTest {
 protected:
  static void SetUpTestSuite() {
    keystore_ = fs::temp_directory_path() / ("asymov_keystore_" + std::to_string(::getpid()));
    fs::remove_all(keystore_);
    const std::string pid = std::to_string(::getpid());
    const std::string make = std::string(MAKE_CA) + " " + keystore_.string() + " ";
    auto run = [](const std::string& command) {
      ASSERT_EQ(std::system((command + " > /dev/null").c_str()), 0) << command;
    };
    run(make + "init");
    run(make + "identity coordinator coordinator --id coordinator-" + pid);
    run(make + "identity roadmap-1 roadmap-worker --id roadmap-1-" + pid);
    run(make + "identity roadmap-2 roadmap-worker --id roadmap-2-" + pid);
    run(make + "identity task-1 task-worker --id task-1-" + pid);
    run(make + "identity client client --servers coordinator-" + pid);
    run(make + "identity gateway coordinator --ros2 --id gateway-" + pid);
    // The test's own status client talks to workers as a coordinator would.
    run(make + "identity probe coordinator --id probe-" + pid);
    run(make + "identity lapsed roadmap-worker --id roadmap-3-" + pid +
        " --not-before 20200101000000Z --not-after 20210101000000Z");
    // A copy of roadmap-1 whose signed permissions were edited after signing: subscribe to every
    // request topic instead of its own.
    const fs::path tampered = keystore_ / "enclaves" / "tampered";
    fs::copy(keystore_ / "enclaves" / "roadmap-1", tampered);
    std::ifstream in(tampered / "permissions.p7s");
    std::stringstream text;
    text << in.rdbuf();
    std::string p7s = text.str();
    const std::string own = "asymov/rpc/roadmap-1-" + pid + "/request";
    const auto at = p7s.find(own);
    ASSERT_NE(at, std::string::npos);
    p7s.replace(at, own.size(), "asymov/rpc/*/request");
    std::ofstream(tampered / "permissions.p7s") << p7s;
  }
  static void TearDownTestSuite() { fs::remove_all(keystore_); }

  void SetUp() override {
    DistributedTest::SetUp();
    security_enclave_ = enclave("probe");
  }

  static std::string readFile(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  static std::string enclave(const std::string& name) { return (keystore_ / "enclaves" / name).string(); }
  static std::vector<std::string> security(const std::string& name) { return {"--security", enclave(name)}; }
  // The client's flags: its enclave, the coordinator, and a generous wait (authenticating with every
  // participant of the team took more than the default 10 s under a full ctest -j2).
  std::vector<std::string> secureClient() const {
    auto args = security("client");
    args.insert(args.end(), {"--coordinator", id("coordinator"), "--wait-coordinator", "40"});
    return args;
  }

  // A roadmap worker started as `process` with enclave `name` stops before READY with exit 30, saying
  // that DDS Security refused the enclave and why (`reason`).
  void expectRefusedAtStartUp(const std::string& name, const std::string& process,
                              const std::string& reason) {
    auto args = security(name);
    args.insert(args.begin(), {"--id", id(process)});
    for (auto& a : domainFlags()) args.push_back(a);
    auto& worker = spawn(ROADMAP_WORKER_BIN, args, name);
    EXPECT_EQ(finish(worker), kExitInputError) << worker.log();
    EXPECT_EQ(worker.log().find("READY"), std::string::npos) << worker.log();
    EXPECT_NE(worker.log().find("DDS Security refused this enclave: "), std::string::npos) << worker.log();
    EXPECT_NE(worker.log().find(reason), std::string::npos) << worker.log();
  }

  // Coordinator (heuristic on the task worker), two roadmap workers and the task worker, each with
  // its own identity.
  void startSecureTeam() {
    startWorker("roadmap-1", security("roadmap-1"));
    startWorker("roadmap-2", security("roadmap-2"));
    auto task = security("task-1");
    task.insert(task.begin(), {"--id", id("task-1")});
    for (auto& a : domainFlags()) task.push_back(a);
    auto& task_worker = spawn(TASK_WORKER_BIN, task, "task-1");
    ASSERT_TRUE(task_worker.waitForLog("READY " + id("task-1"), kStart)) << task_worker.log();
    auto coordinator = security("coordinator");
    for (const char* a : {"--min-workers", "2", "--task-worker"}) coordinator.push_back(a);
    coordinator.push_back(id("task-1"));
    startCoordinator("coordinator", coordinator);
  }

  static fs::path keystore_;
};

fs::path SecurityTest::keystore_;

TEST_F(SecurityTest, SecureTeamPlansB1AsWithoutSecurity) {
  const auto reference = embeddedActions("b1");
  ASSERT_FALSE(reference.empty());
  startSecureTeam();
  auto client = secureClient();
  ASSERT_EQ(finish(startPlan("secure", "b1", true, client)), 0) << children_.back()->log();
  const auto plan = readPlan("secure");
  EXPECT_EQ(actions(plan), reference);
  const auto& stats = plan["statistics"];
  EXPECT_EQ(stats["distributed"]["roadmaps_by_worker"].size(), 2u) << stats.dump();
  EXPECT_EQ(stats["distributed"]["local_fallbacks"], 0) << stats.dump();
  const std::string heuristic = stats.value("heuristic", "");
  EXPECT_EQ(heuristic.rfind("task worker " + id("task-1"), 0), 0u) << heuristic;
  EXPECT_EQ(heuristic.find("fell back"), std::string::npos) << heuristic;
  EXPECT_EQ(validate("secure"), 0);
}

TEST_F(SecurityTest, AParticipantWithoutCertificatesDiscoversAndReadsNothing) {
  startSecureTeam();
  // An outsider on the same domain and transport: no enclave.
  transport::TransportOptions options;
  options.domain_id = domain_;
  auto outsider = transport::ParticipantFactory::create(options, "outsider");
  ASSERT_TRUE(outsider.isOk()) << outsider.status().toString();
  std::atomic<int> samples{0};
  std::atomic<int> matches{0};
  auto count = [&](auto&&...) { ++samples; };
  auto matched = [&](const transport::fdds::SubscriptionMatchedStatus& s) {
    if (s.current_count_change > 0) ++matches;
  };
  // A reader of `topic` on the outsider that counts what it matches and reads.
  auto listen = [&]<typename PubSubT>(PubSubT*, const std::string& topic, const char* profile) {
    typename transport::Subscriber<PubSubT>::Callbacks callbacks;
    callbacks.on_sample = count;
    callbacks.on_matched = matched;
    auto subscriber = transport::Subscriber<PubSubT>::create(*outsider, topic, profile, callbacks);
    EXPECT_TRUE(subscriber.isOk()) << topic;
    return subscriber.isOk() ? std::move(*subscriber) : nullptr;
  };
  auto roster = listen(static_cast<presence::WorkerAnnouncementPubSubType*>(nullptr),
                       transport::kPresenceTopic, transport::kPresenceReaderProfile);
  auto replies = listen(static_cast<envelope::ReplyBatchPubSubType*>(nullptr),
                        "asymov/rpc/" + id("coordinator") + "/reply", transport::kRpcReaderProfile);
  auto requests = listen(static_cast<envelope::RequestBatchPubSubType*>(nullptr),
                         "asymov/rpc/" + id("roadmap-1") + "/request", transport::kRpcReaderProfile);
  auto progress = listen(static_cast<plan_service::PlanProgressPubSubType*>(nullptr), "asymov/plan_progress",
                         transport::kRpcReaderProfile);
  ASSERT_TRUE(roster && replies && requests && progress);

  // A secure client plans meanwhile: requests, replies, progress and presence all flow.
  auto client = secureClient();
  ASSERT_EQ(finish(startPlan("secure", "b1", true, client)), 0) << children_.back()->log();
  // A client without certificates finds no coordinator.
  auto& plain = startPlan("plain", "b1", true, {"--wait-coordinator", "3"});
  EXPECT_EQ(finish(plain), kExitUnavailable) << plain.log();
  EXPECT_NE(plain.log().find("no asymov coordinator"), std::string::npos) << plain.log();

  EXPECT_EQ(matches.load(), 0) << "the outsider matched a secure writer";
  EXPECT_EQ(samples.load(), 0) << "the outsider read secure samples";
  // The outsider's readers do work: a worker without security is seen at once.
  auto plain_args = domainFlags();
  plain_args.insert(plain_args.end(), {"--id", id("plain-worker")});
  auto& plain_worker = spawn(ROADMAP_WORKER_BIN, plain_args, "plain-worker");
  ASSERT_TRUE(plain_worker.waitForLog("READY", kStart)) << plain_worker.log();
  const auto until = std::chrono::steady_clock::now() + kStart;
  while (samples.load() == 0 && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(20ms);
  EXPECT_GT(samples.load(), 0) << "the outsider did not even see a worker without security";
  // What DDS Security leaves in the clear: participant announcements (SPDP), counted here.
  std::printf(
      "the outsider discovered %zu participants (the team's 4, the client's and the plain worker's "
      "announcements)\n",
      (*outsider)->discoveredParticipants());
  // Nobody of the team discovered the outsider either: the coordinator planned with its two workers
  // and the outsider's endpoints never matched (checked above); its own participant discovery of
  // the team's SPDP announcements is what DDS Security leaves in the clear (docs/security.md).
}

TEST_F(SecurityTest, AWorkersIdentityCannotSendPlanRequests) {
  startSecureTeam();
  auto args = security("roadmap-1");
  args.insert(args.end(), {"--coordinator", id("coordinator"), "--wait-coordinator", "40"});
  auto& intruder = startPlan("intruder", "b1", true, args);
  EXPECT_EQ(finish(intruder), kExitInputError) << intruder.log();
  EXPECT_NE(intruder.log().find("PERMISSION_DENIED"), std::string::npos) << intruder.log();
  EXPECT_NE(intruder.log().find("asymov/rpc/" + id("coordinator") + "/"), std::string::npos)
      << intruder.log();
  EXPECT_FALSE(fs::exists(planPath("intruder")));
  // The coordinator still serves its own client.
  auto client = secureClient();
  EXPECT_EQ(finish(startPlan("secure", "b5", true, client)), 0) << children_.back()->log();
}

// Rotating an identity (make-ca.sh identity again: a new key and certificate, the same grant) and
// restarting the process under it: the team takes it back.
TEST_F(SecurityTest, ARotatedIdentityRejoinsTheTeam) {
  startSecureTeam();
  const std::string before = readFile(fs::path(enclave("roadmap-2")) / "cert.pem");
  ASSERT_EQ(std::system((std::string(MAKE_CA) + " " + keystore_.string() +
                         " identity roadmap-2 roadmap-worker --id " + id("roadmap-2") + " > /dev/null")
                            .c_str()),
            0);
  EXPECT_NE(readFile(fs::path(enclave("roadmap-2")) / "cert.pem"), before);
  auto& old = *children_[1];
  old.signal(SIGTERM);
  ASSERT_TRUE(old.waitExit(kStart));
  clients_.erase("roadmap-2");
  startWorker("roadmap-2", security("roadmap-2"));  // READY, and the test's probe reaches it
  auto client = secureClient();
  ASSERT_EQ(finish(startPlan("secure", "b5", true, client)), 0) << children_.back()->log();
  const auto stats = readPlan("secure")["statistics"]["distributed"];
  EXPECT_EQ(stats["local_fallbacks"], 0) << stats.dump();
}

// The ROS 2 topics are the gateway's: a coordinator identity without the --ros2 grant cannot serve
// them, one with it can.
TEST_F(SecurityTest, TheRos2TopicsNeedTheGatewayGrant) {
  auto plain = security("coordinator");
  plain.insert(plain.end(), {"--id", id("coordinator"), "--ros2", "--embedded-roadmaps"});
  for (auto& a : domainFlags()) plain.push_back(a);
  auto& refused = spawn(COORDINATOR_BIN, plain, "coordinator-ros2");
  EXPECT_EQ(finish(refused), kExitInputError) << refused.log();
  EXPECT_NE(refused.log().find("PERMISSION_DENIED"), std::string::npos) << refused.log();
  EXPECT_NE(refused.log().find("rt/asymov/"), std::string::npos) << refused.log();
  EXPECT_EQ(refused.log().find("READY"), std::string::npos) << refused.log();
  startCoordinator("gateway", {"--ros2", "--embedded-roadmaps", "--security", enclave("gateway")});
}

TEST_F(SecurityTest, TamperedPermissionsAreRefusedAtStartUp) {
  expectRefusedAtStartUp("tampered", "roadmap-1", "tampered/permissions.p7s: its signature does not verify");
}

TEST_F(SecurityTest, ExpiredCertificateIsRefusedAtStartUp) {
  expectRefusedAtStartUp("lapsed", "roadmap-3", "lapsed/cert.pem: certificate has expired");
}

TEST_F(SecurityTest, AnIncompleteEnclaveIsAnInputError) {
  const fs::path partial = dir_ / "partial";
  fs::create_directories(partial);
  fs::copy_file(fs::path(enclave("roadmap-1")) / "cert.pem", partial / "cert.pem");
  auto& worker = spawn(ROADMAP_WORKER_BIN, {"--security", partial.string()}, "partial");
  EXPECT_EQ(finish(worker), kExitInputError) << worker.log();
  EXPECT_NE(worker.log().find((partial / "identity_ca.cert.pem").string() + ": missing from the enclave"),
            std::string::npos)
      << worker.log();
}

}  // namespace
}  // namespace asymov::distributed_test
