// Multi-process transport tests: the test process talks to transport_test_peer processes (real
// separate processes with their own participants) over SHM and UDP-only. Each test uses its own
// domain id and pid-unique worker ids, so tests never cross-talk. Generous deadlines throughout;
// every wait is for an event (discovery, a log line), never a fixed sleep that must be long enough.
#include <asymov/idl/envelopePubSubTypes.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <future>
#include <set>
#include <string>
#include <vector>

#include "asymov/transport/participant.h"
#include "asymov/transport/presence.h"
#include "asymov/transport/publisher.h"
#include "asymov/transport/rpc_client.h"
#include "asymov/transport/rpc_types.h"
#include "asymov/transport/shm_cleanup.h"
#include "asymov/transport/shm_participant_id.h"
#include "asymov/transport/subscriber.h"
#include "child_process.h"
#include "peer_server.h"

namespace asymov::transport {
namespace {

using testing::ChildProcess;
using testing::toBytes;
using testing::toString;
using namespace std::chrono_literals;

constexpr auto kDiscovery = 20s;  // upper bound for discovery on a loaded machine
constexpr auto kLong = 30s;

class MultiProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    tag_ = std::string(info->name()) + "-" + std::to_string(::getpid());
    // Distinct per process (ctest runs each test in its own process); 100..199.
    options_.domain_id = 100 + static_cast<std::uint32_t>(::getpid() % 100);
    log_dir_ = std::filesystem::temp_directory_path() / ("asymov_transport_" + tag_);
    std::filesystem::create_directories(log_dir_);
  }
  void TearDown() override {
    if (!HasFailure()) std::filesystem::remove_all(log_dir_);
  }

  std::unique_ptr<ChildProcess> startServer(const std::string& id, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"server",
                                  "--id",
                                  id,
                                  "--domain",
                                  std::to_string(options_.domain_id),
                                  "--transport",
                                  std::string(transportModeName(options_.mode))};
    args.insert(args.end(), extra.begin(), extra.end());
    auto child =
        std::make_unique<ChildProcess>(TRANSPORT_TEST_PEER, args, (log_dir_ / (id + ".log")).string());
    EXPECT_GT(child->pid(), 0);
    EXPECT_TRUE(child->waitForLog("READY " + id, kDiscovery)) << child->log();
    return child;
  }

  std::shared_ptr<Participant> participant() {
    auto p = ParticipantFactory::create(options_, "test-" + tag_);
    EXPECT_TRUE(p.isOk()) << p.status().toString();
    return p.isOk() ? *p : nullptr;
  }

  std::unique_ptr<RpcClient> connect(const std::shared_ptr<Participant>& p, const std::string& server_id,
                                     RpcClientOptions options = {}) {
    options.server_id = server_id;
    auto client = RpcClient::create(p, options);
    EXPECT_TRUE(client.isOk()) << client.status().toString();
    if (!client.isOk()) return nullptr;
    Status ready = (*client)->waitForServer(Deadline::in(kDiscovery));
    EXPECT_TRUE(ready.isOk()) << ready.toString();
    return std::move(*client);
  }

  // A client that sends every call at once (flush_delay 0).
  std::unique_ptr<RpcClient> connectUnbatched(const std::shared_ptr<Participant>& p,
                                              const std::string& server_id) {
    RpcClientOptions options;
    options.flush_delay = std::chrono::microseconds(0);
    return connect(p, server_id, options);
  }

  void expectEchoes(RpcClient& client, int count) {
    std::vector<std::future<RpcReply>> futures;
    for (int i = 0; i < count; ++i) {
      futures.push_back(client.call("echo", toBytes("payload-" + std::to_string(i)), Deadline::in(kLong)));
    }
    client.flush();
    for (int i = 0; i < count; ++i) {
      RpcReply reply = futures[static_cast<std::size_t>(i)].get();
      ASSERT_TRUE(reply.status.isOk()) << reply.status.toString();
      EXPECT_EQ(toString(reply.payload), "payload-" + std::to_string(i));
    }
  }

  // Asks `client`'s server for its stats until it has counted `requests` requests (this call among
  // them); false after kDiscovery.
  static bool waitUntilServerCounts(RpcClient& client, int requests) {
    const std::string counted = "requests=" + std::to_string(requests);
    const auto deadline = Deadline::in(kDiscovery);
    while (!deadline.expired()) {
      if (toString(client.call("stats", {}, Deadline::in(kLong)).get().payload).find(counted) !=
          std::string::npos)
        return true;
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }

  std::string id(const std::string& base) const { return base + "-" + std::to_string(::getpid()); }

  // A Fast DDS discovery server on a pid-derived port (+ port_offset); a server and this test are
  // its clients in `mode`; 10 echoes go through.
  void expectEchoesThroughDiscoveryServer(TransportMode mode, int port_offset, const std::string& name) {
    const int port = 20000 + (::getpid() + port_offset) % 20000;
    const std::string address = "127.0.0.1:" + std::to_string(port);
    ChildProcess discovery(FAST_DISCOVERY_SERVER, {"-i", "0", "-l", "127.0.0.1", "-p", std::to_string(port)},
                           (log_dir_ / "discovery.log").string());
    ASSERT_GT(discovery.pid(), 0);
    options_.mode = mode;
    options_.discovery_server = address;
    auto server = startServer(id(name), {"--discovery-server", address});
    auto p = participant();
    auto client = connect(p, id(name));
    ASSERT_TRUE(client);
    expectEchoes(*client, 10);
  }

  std::string tag_;
  TransportOptions options_;
  std::filesystem::path log_dir_;
};

TEST_F(MultiProcessTest, RequestReplyOverSharedMemory) {
  options_.mode = TransportMode::kShmOnly;
  auto server = startServer(id("shm"));
  auto p = participant();
  auto client = connect(p, id("shm"));
  ASSERT_TRUE(client);
  expectEchoes(*client, 20);
}

TEST_F(MultiProcessTest, RequestReplyOverUdpOnly) {
  options_.mode = TransportMode::kUdpOnly;
  auto server = startServer(id("udp"));
  auto p = participant();
  auto client = connect(p, id("udp"));
  ASSERT_TRUE(client);
  expectEchoes(*client, 20);
}

TEST_F(MultiProcessTest, ClientAndServerAreBothSeparateProcesses) {
  auto server = startServer(id("pair"));
  ChildProcess client(
      TRANSPORT_TEST_PEER,
      {"client", "--server", id("pair"), "--count", "50", "--domain", std::to_string(options_.domain_id)},
      (log_dir_ / "client.log").string());
  ASSERT_TRUE(client.waitExit(60s)) << client.log();
  EXPECT_EQ(client.exitCode(), 0) << client.log();
  EXPECT_NE(client.log().find("OK 50"), std::string::npos) << client.log();
}

TEST_F(MultiProcessTest, HundredRequestsGoInOneBatch) {
  auto server = startServer(id("batch"));
  auto p = participant();
  RpcClientOptions options;
  options.max_batch_requests = 100;
  options.flush_delay = std::chrono::seconds(10);  // only the size limit may flush
  auto client = connect(p, id("batch"), options);
  ASSERT_TRUE(client);
  std::vector<std::future<RpcReply>> futures;
  for (int i = 0; i < 100; ++i)
    futures.push_back(client->call("echo", toBytes(std::to_string(i)), Deadline::in(kLong)));
  for (int i = 0; i < 100; ++i) {
    RpcReply reply = futures[static_cast<std::size_t>(i)].get();
    ASSERT_TRUE(reply.status.isOk()) << reply.status.toString();
    EXPECT_EQ(toString(reply.payload), std::to_string(i));
  }
  EXPECT_EQ(client->stats().batches_sent, 1u);
  EXPECT_EQ(client->stats().requests_sent, 100u);
}

TEST_F(MultiProcessTest, TwoClientsOfOneParticipantGetTheirOwnReplies) {
  auto server = startServer(id("two"));
  auto p = participant();
  auto first = connect(p, id("two"));
  auto second = connect(p, id("two"));
  ASSERT_TRUE(first && second);
  EXPECT_NE(first->clientId(), second->clientId());
  auto a = first->call("echo", toBytes("first"), Deadline::in(kLong));
  auto b = second->call("echo", toBytes("second"), Deadline::in(kLong));
  first->flush();
  second->flush();
  EXPECT_EQ(toString(a.get().payload), "first");
  EXPECT_EQ(toString(b.get().payload), "second");
}

TEST_F(MultiProcessTest, DelayedFlushSendsSmallBatches) {
  auto server = startServer(id("delay"));
  auto p = participant();
  RpcClientOptions options;
  options.flush_delay = std::chrono::milliseconds(20);
  auto client = connect(p, id("delay"), options);
  ASSERT_TRUE(client);
  auto a = client->call("echo", toBytes("a"), Deadline::in(kLong));
  auto b = client->call("echo", toBytes("b"), Deadline::in(kLong));
  EXPECT_EQ(toString(a.get().payload), "a");  // sent by the delay timer, no flush() call
  EXPECT_EQ(toString(b.get().payload), "b");
  EXPECT_EQ(client->stats().requests_sent, 2u);
}

TEST_F(MultiProcessTest, DeadlineExceededOnSleepingServer) {
  auto server = startServer(id("sleepy"));
  auto p = participant();
  auto client = connect(p, id("sleepy"));
  ASSERT_TRUE(client);
  RpcReply reply = client->call("sleep", toBytes("20000"), Deadline::in(300ms)).get();
  EXPECT_EQ(reply.status.code(), StatusCode::kDeadlineExceeded) << reply.status.toString();
  // The server stopped the handler (told by the client) and still serves.
  expectEchoes(*client, 3);
}

TEST_F(MultiProcessTest, CancellationReachesTheServer) {
  auto server = startServer(id("cancel"), {"--threads", "2"});
  auto p = participant();
  auto client = connect(p, id("cancel"));
  ASSERT_TRUE(client);
  CancelToken token;
  auto future = client->call("sleep", toBytes("25000"), Deadline(Clock::now() + kLong, token));
  // Wait until the server has the request, then cancel.
  auto deadline = Deadline::in(kDiscovery);
  std::string stats;
  while (!deadline.expired()) {
    stats = toString(client->call("stats", {}, Deadline::in(kLong)).get().payload);
    if (stats.find("requests=2") != std::string::npos) break;  // the sleep and this stats call
    std::this_thread::sleep_for(10ms);
  }
  token.cancel();
  RpcReply reply = future.get();
  EXPECT_EQ(reply.status.code(), StatusCode::kCancelled) << reply.status.toString();
  // The Cancel message reaches the server asynchronously: poll its counters.
  deadline = Deadline::in(kDiscovery);
  do {
    stats = toString(client->call("stats", {}, Deadline::in(kLong)).get().payload);
    if (stats.find("cancels=1") != std::string::npos) break;
    std::this_thread::sleep_for(10ms);
  } while (!deadline.expired());
  EXPECT_NE(stats.find("cancels=1"), std::string::npos) << stats;
  expectEchoes(*client, 2);  // the handler thread is free again
}

TEST_F(MultiProcessTest, SigkilledServerGivesUnavailableBeforeDeadline) {
  options_.mode = TransportMode::kShmOnly;
  const std::string server_id = id("victim");
  auto server = startServer(server_id, {"--role", "echo"});
  auto p = participant();
  auto monitor = PresenceMonitor::create(p);
  ASSERT_TRUE(monitor.isOk());
  ASSERT_TRUE((*monitor)->waitForWorker(server_id, Deadline::in(kDiscovery)));
  auto client = connect(p, server_id);
  ASSERT_TRUE(client);
  auto future = client->call("sleep", toBytes("60000"), Deadline::in(kLong));
  // Kill it mid-request: once the server counts the sleep (and this stats call).
  ASSERT_TRUE(waitUntilServerCounts(*client, 2));
  std::set<std::string> before_kill;  // shared-memory files, the victim's among them
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm"))
    before_kill.insert(entry.path().filename().string());
  server->signal(SIGKILL);
  ASSERT_TRUE(server->waitExit(10s));
  RpcReply reply = future.get();
  // A DEADLINE_EXCEEDED here would mean the loss went unnoticed until the 30 s deadline.
  EXPECT_EQ(reply.status.code(), StatusCode::kUnavailable) << reply.status.toString();
  EXPECT_NE(reply.status.message().find(server_id), std::string::npos);
  EXPECT_TRUE((*monitor)->waitForLoss(server_id, Deadline::in(kDiscovery)));
  // New calls fail fast too.
  EXPECT_EQ(client->call("echo", {}, Deadline::in(kLong)).get().status.code(), StatusCode::kUnavailable);
  // The killed process left its shared-memory segment behind; clean it. (A test running beside this
  // one may have cleaned it first: then a file there before the kill is gone.)
  ShmCleanReport report = cleanStaleSharedMemory();
  std::size_t gone = 0;
  for (const auto& name : before_kill) gone += std::filesystem::exists("/dev/shm/" + name) ? 0 : 1;
  EXPECT_GE(report.zombie_segments + report.zombie_ports + gone, 1u);
  EXPECT_GE(report.in_use, 1u);  // ours, still open, was left alone
}

// The port lock files ("_el") of this test's domain in /dev/shm.
std::set<std::string> portLocks(std::uint32_t domain) {
  std::set<std::string> out;
  const int first = ShmParticipantId::metatrafficPort(static_cast<int>(domain), 0);
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm")) {
    const std::string name = entry.path().filename().string();
    const std::string prefix = "fastrtps_port";
    if (name.rfind(prefix, 0) != 0 || name.size() < 3 || name.substr(name.size() - 3) != "_el") continue;
    const int port = std::atoi(name.c_str() + prefix.size());
    if (port >= first && port < first + 2 * (ShmParticipantId::kMaxId + 1)) out.insert(name);
  }
  return out;
}

TEST_F(MultiProcessTest, AProcessStartedAfterASigkillDoesNotTakeTheKilledOnesPortsAndIsHeard) {
  // A peer that wrote to a process over shared memory keeps that process's port open; if the next
  // process takes the killed one's participant id (Fast DDS's lowest free id), it resets the port
  // and the peer goes on writing into the dead one's segment: the new process is never heard from
  // (the soak's clients answered "no asymov coordinator" after a worker was killed mid-request).
  const std::string victim_id = id("victim");
  const auto before = portLocks(options_.domain_id);
  auto victim = startServer(victim_id);
  auto p = participant();
  auto client = connectUnbatched(p, victim_id);
  ASSERT_TRUE(client);
  expectEchoes(*client, 3);
  auto future = client->call("sleep", toBytes("60000"), Deadline::in(kLong));
  ASSERT_TRUE(waitUntilServerCounts(*client, 5));  // 3 echoes, the sleep, this stats call
  std::set<std::string> victims;                   // the killed process's port locks
  for (const auto& name : portLocks(options_.domain_id)) {
    if (!before.count(name)) victims.insert(name);
  }
  victim->signal(SIGKILL);
  ASSERT_TRUE(victim->waitExit(10s));
  EXPECT_EQ(future.get().status.code(), StatusCode::kUnavailable);
  // Its port locks stay behind (unlocked): the next process must not take those ports.
  const auto after_kill = portLocks(options_.domain_id);
  for (const auto& name : victims) EXPECT_TRUE(after_kill.count(name)) << name;
  const std::string next_id = id("next");
  auto next = startServer(next_id);
  std::set<std::string> taken;
  for (const auto& name : portLocks(options_.domain_id)) {
    if (!after_kill.count(name)) taken.insert(name);
  }
  EXPECT_FALSE(taken.empty()) << "the new process reset the killed one's ports";
  for (const auto& name : taken) EXPECT_FALSE(victims.count(name)) << name;
  // And the peer that wrote to the killed process hears the new one.
  auto again = connectUnbatched(p, next_id);
  ASSERT_TRUE(again);
  expectEchoes(*again, 3);
}

TEST_F(MultiProcessTest, ProtocolVersionMismatchIsRefused) {
  const std::string server_id = id("future");
  auto server =
      startServer(server_id, {"--role", "echo", "--protocol-version", std::to_string(protocolVersion() + 1)});
  auto p = participant();
  auto monitor = PresenceMonitor::create(p);
  ASSERT_TRUE(monitor.isOk());
  ASSERT_TRUE((*monitor)->waitForRefused(server_id, Deadline::in(kDiscovery)));
  EXPECT_FALSE((*monitor)->worker(server_id).has_value());
  auto client = connect(p, server_id);
  ASSERT_TRUE(client);
  RpcReply reply = client->call("echo", toBytes("x"), Deadline::in(kLong)).get();
  EXPECT_EQ(reply.status.code(), StatusCode::kFailedPrecondition) << reply.status.toString();
  EXPECT_NE(reply.status.message().find("protocol version"), std::string::npos) << reply.status.toString();
  EXPECT_TRUE(server->waitForLog("refusing requests of client", 5s)) << server->log();
}

TEST_F(MultiProcessTest, PresenceListsWorkersAndSeesThemLeave) {
  const std::string server_id = id("worker");
  auto server = startServer(server_id, {"--role", "roadmap", "--threads", "3"});
  auto p = participant();
  auto monitor = PresenceMonitor::create(p);
  ASSERT_TRUE(monitor.isOk());
  ASSERT_TRUE((*monitor)->waitForWorker(server_id, Deadline::in(kDiscovery)));
  auto info = (*monitor)->worker(server_id);
  ASSERT_TRUE(info.has_value());
  EXPECT_EQ(info->role, "roadmap");
  EXPECT_EQ(info->capacity, 3u);
  EXPECT_EQ(info->protocol_version, protocolVersion());
  EXPECT_EQ(info->pid, server->pid());
  server->signal(SIGTERM);  // clean exit: the announcement is disposed
  ASSERT_TRUE(server->waitExit(10s));
  EXPECT_EQ(server->exitCode(), 0);
  EXPECT_TRUE((*monitor)->waitForLoss(server_id, Deadline::in(kDiscovery)));
}

TEST_F(MultiProcessTest, HandlerErrorsBecomeStatuses) {
  auto server = startServer(id("errors"));
  auto p = participant();
  auto client = connect(p, id("errors"));
  ASSERT_TRUE(client);
  RpcReply thrown = client->call("throw", {}, Deadline::in(kLong)).get();
  EXPECT_EQ(thrown.status.code(), StatusCode::kInternal);
  EXPECT_NE(thrown.status.message().find("boom"), std::string::npos) << thrown.status.toString();
  EXPECT_EQ(thrown.status.source(), id("errors"));
  RpcReply unknown = client->call("no_such_method", {}, Deadline::in(kLong)).get();
  EXPECT_EQ(unknown.status.code(), StatusCode::kUnimplemented);
  EXPECT_NE(unknown.status.message().find("no_such_method"), std::string::npos);
  expectEchoes(*client, 2);  // the server survived
}

TEST_F(MultiProcessTest, RequestReplyThroughDiscoveryServer) {
  expectEchoesThroughDiscoveryServer(TransportMode::kDiscoveryClient, 0, "ds");
}

TEST_F(MultiProcessTest, RequestReplyThroughDiscoveryServerOverUdpOnly) {
  // What hosts that must not share memory use (the network-namespace test): discovery server, UDP data.
  expectEchoesThroughDiscoveryServer(TransportMode::kDiscoveryClientUdp, 7, "dsudp");
}

TEST_F(MultiProcessTest, RequestReplyWithStaticUnicastPeers) {
  options_.mode = TransportMode::kStaticPeers;
  options_.peers = {"127.0.0.1"};
  auto server = startServer(id("peers"), {"--peers", "127.0.0.1"});
  auto p = participant();
  auto client = connect(p, id("peers"));
  ASSERT_TRUE(client);
  expectEchoes(*client, 10);
}

// DDS discovery is not symmetric: a server can receive a request before its reply writer has
// matched the client's reply reader. The reply waits for that match instead of being written to
// nobody (the client would wait for its deadline). Here the reply reader is created only after the
// server has handled the request.
TEST_F(MultiProcessTest, ReplyWaitsForTheClientsReaderToBeMatched) {
  const std::string server_id = id("late");
  auto server = startServer(server_id);
  auto raw = participant();
  auto writer =
      Publisher<envelope::RequestBatchPubSubType>::create(raw, rpcRequestTopic(server_id), kRpcWriterProfile);
  ASSERT_TRUE(writer.isOk()) << writer.status().toString();
  ASSERT_TRUE((*writer)->waitForMatch(1, Deadline::in(kDiscovery)));
  envelope::Request request;
  request.correlation_id(7);
  request.method("echo");
  request.deadline_ns(deadlineToWireNs(Deadline::in(kLong)));
  request.payload(toBytes("late reader"));
  envelope::RequestBatch batch;
  batch.protocol_version(protocolVersion());
  batch.client_id("raw-client");
  batch.server_id(server_id);
  batch.requests({request});
  ASSERT_TRUE((*writer)->write(batch).isOk());

  // Another participant's client watches the server until it has handled the raw request.
  auto other = ParticipantFactory::create(options_, "watch-" + tag_);
  ASSERT_TRUE(other.isOk()) << other.status().toString();
  auto watcher = connect(*other, server_id);
  ASSERT_TRUE(watcher);
  bool handled = false;
  for (int i = 0; i < 400 && !handled; ++i) {
    RpcReply stats = watcher->call("stats", {}, Deadline::in(kLong)).get();
    ASSERT_TRUE(stats.status.isOk()) << stats.status.toString();
    // The raw request and this stats request (and the earlier ones) are all counted.
    handled = toString(stats.payload).rfind("requests=" + std::to_string(i + 2), 0) == 0;
    if (!handled) std::this_thread::sleep_for(10ms);
  }
  ASSERT_TRUE(handled);

  std::promise<envelope::ReplyBatch> got;
  Subscriber<envelope::ReplyBatchPubSubType>::Callbacks callbacks;
  callbacks.on_sample = [&got, done = false](envelope::ReplyBatch&& b, const fdds::SampleInfo&) mutable {
    if (b.client_id() != "raw-client" || done) return;
    done = true;
    got.set_value(std::move(b));
  };
  auto reader = Subscriber<envelope::ReplyBatchPubSubType>::create(raw, rpcReplyTopic(server_id),
                                                                   kRpcReaderProfile, std::move(callbacks));
  ASSERT_TRUE(reader.isOk()) << reader.status().toString();
  auto future = got.get_future();
  ASSERT_EQ(future.wait_for(kLong), std::future_status::ready)
      << "the reply was written before the match and lost";
  const auto reply = future.get();
  ASSERT_EQ(reply.replies().size(), 1u);
  EXPECT_EQ(reply.replies()[0].correlation_id(), 7u);
  EXPECT_EQ(toString(reply.replies()[0].payload()), "late reader");
}

// A request queued behind a long one is acknowledged on arrival, not when its handler starts: with a
// 500 ms acknowledgement timeout, a call waiting 1.5 s for the server's only thread still succeeds.
TEST_F(MultiProcessTest, QueuedRequestIsAcknowledgedOnArrival) {
  auto server = startServer(id("queue"), {"--threads", "1"});
  auto p = participant();
  RpcClientOptions options;
  options.ack_timeout = 500ms;
  auto client = connect(p, id("queue"), options);
  ASSERT_TRUE(client);
  auto slow = client->call("sleep", toBytes("1500"), Deadline::in(kLong));
  auto queued = client->call("echo", toBytes("behind"), Deadline::in(kLong));
  client->flush();
  RpcReply first = slow.get();
  RpcReply second = queued.get();
  EXPECT_TRUE(first.status.isOk()) << first.status.toString();
  ASSERT_TRUE(second.status.isOk()) << second.status.toString();
  EXPECT_EQ(toString(second.payload), "behind");
  EXPECT_EQ(client->stats().unacknowledged, 0u);
}

// A "server" whose endpoints match but that never acknowledges (as when its side of the match was
// being rebuilt as the request went out): the call is UNAVAILABLE after the acknowledgement timeout,
// long before its deadline, and the server is told to cancel it.
TEST_F(MultiProcessTest, UnacknowledgedCallIsUnavailableAndCancelled) {
  const std::string server_id = id("silent");
  auto silent = ParticipantFactory::create(options_, "silent-" + tag_);
  ASSERT_TRUE(silent.isOk()) << silent.status().toString();
  std::promise<std::uint64_t> asked;
  std::promise<std::vector<std::uint64_t>> cancelled_ids;
  Subscriber<envelope::RequestBatchPubSubType>::Callbacks on_request;
  on_request.on_sample = [&asked, done = false](envelope::RequestBatch&& b, const fdds::SampleInfo&) mutable {
    if (done || b.requests().empty()) return;
    done = true;
    asked.set_value(b.requests()[0].acknowledge() ? b.requests()[0].correlation_id() : 0);
  };
  Subscriber<envelope::CancelRequestPubSubType>::Callbacks on_cancel;
  on_cancel.on_sample = [&cancelled_ids, done = false](envelope::CancelRequest&& c,
                                                       const fdds::SampleInfo&) mutable {
    if (done) return;
    done = true;
    cancelled_ids.set_value(c.correlation_ids());
  };
  auto requests = Subscriber<envelope::RequestBatchPubSubType>::create(
      *silent, rpcRequestTopic(server_id), kRpcReaderProfile, std::move(on_request));
  auto cancels = Subscriber<envelope::CancelRequestPubSubType>::create(
      *silent, rpcCancelTopic(server_id), kRpcReaderProfile, std::move(on_cancel));
  auto replies =
      Publisher<envelope::ReplyBatchPubSubType>::create(*silent, rpcReplyTopic(server_id), kRpcWriterProfile);
  ASSERT_TRUE(requests.isOk() && cancels.isOk() && replies.isOk());

  auto p = participant();
  RpcClientOptions options;
  options.ack_timeout = 500ms;
  auto client = connect(p, server_id, options);
  ASSERT_TRUE(client);
  ASSERT_TRUE((*cancels)->waitForMatch(1, Deadline::in(kDiscovery)));
  const auto sent = Clock::now();
  RpcReply reply = client->call("echo", toBytes("x"), Deadline::in(kLong)).get();
  const auto waited = Clock::now() - sent;
  EXPECT_EQ(reply.status.code(), StatusCode::kUnavailable) << reply.status.toString();
  EXPECT_NE(reply.status.message().find("did not acknowledge"), std::string::npos) << reply.status.toString();
  EXPECT_GE(waited, 500ms);
  EXPECT_LT(waited, kLong);  // not the deadline
  EXPECT_EQ(client->stats().unacknowledged, 1u);
  auto asked_future = asked.get_future();
  ASSERT_EQ(asked_future.wait_for(kDiscovery), std::future_status::ready);
  const std::uint64_t id = asked_future.get();
  EXPECT_EQ(id, reply.correlation_id);  // the request asked for an acknowledgement
  auto cancel_future = cancelled_ids.get_future();
  ASSERT_EQ(cancel_future.wait_for(kDiscovery), std::future_status::ready);
  EXPECT_EQ(cancel_future.get(), std::vector<std::uint64_t>{id});
}

// Reliable writers keep every sample until its readers acknowledge it. With Fast DDS's default
// heartbeat period (3 s) and piggybacked heartbeats rare over shared memory (they follow the send
// buffer's size), a busy server's reply history grew to hundreds of samples, every write scanned it,
// and a round trip over SHM cost 560 us. The RPC writers heartbeat every 10 ms.
TEST_F(MultiProcessTest, RepliesAreAcknowledgedWithinTensOfMilliseconds) {
  auto server = startServer(id("acks"), {"--threads", "1"});
  auto p = participant();
  auto client = connectUnbatched(p, id("acks"));
  ASSERT_TRUE(client);
  for (int i = 0; i < 300; ++i) {
    RpcReply reply = client->call("echo", Bytes(32, 7), Deadline::in(kLong)).get();
    ASSERT_TRUE(reply.status.isOk()) << reply.status.toString();
  }
  RpcReply acked = client->call("acknowledged", toBytes("300"), Deadline::in(kLong)).get();
  ASSERT_TRUE(acked.status.isOk()) << acked.status.toString();
  EXPECT_EQ(toString(acked.payload), "acknowledged");
}

// A handler registered Dispatch::kInline runs on the DDS thread: it answers while the one pool
// thread is busy, and a pooled call waits behind the busy one.
TEST_F(MultiProcessTest, InlineHandlerAnswersWhileThePoolIsBusy) {
  auto server = startServer(id("inline"), {"--threads", "1"});
  auto p = participant();
  auto client = connectUnbatched(p, id("inline"));
  ASSERT_TRUE(client);
  auto sleeping = client->call("sleep", toBytes("1500"), Deadline::in(kLong));
  std::this_thread::sleep_for(200ms);  // the sleep has started on the pool thread
  auto pooled = client->call("echo", toBytes("pooled"), Deadline::in(kLong));
  RpcReply fast = client->call("echo_inline", toBytes("inline"), Deadline::in(kLong)).get();
  ASSERT_TRUE(fast.status.isOk()) << fast.status.toString();
  EXPECT_EQ(toString(fast.payload), "inline");
  EXPECT_EQ(pooled.wait_for(0ms), std::future_status::timeout) << "the pooled echo did not wait";
  EXPECT_EQ(sleeping.wait_for(0ms), std::future_status::timeout);
  EXPECT_TRUE(sleeping.get().status.isOk());
  EXPECT_EQ(toString(pooled.get().payload), "pooled");
}

TEST_F(MultiProcessTest, CallWithoutServerIsUnavailableAtOnce) {
  auto p = participant();
  RpcClientOptions options;
  options.server_id = id("nobody");
  auto client = RpcClient::create(p, options);
  ASSERT_TRUE(client.isOk());
  EXPECT_EQ((*client)->call("echo", {}, Deadline::in(kLong)).get().status.code(), StatusCode::kUnavailable);
  EXPECT_EQ((*client)->waitForServer(Deadline::in(200ms)).code(), StatusCode::kUnavailable);
}

}  // namespace
}  // namespace asymov::transport
