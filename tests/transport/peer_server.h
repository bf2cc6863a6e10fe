// The test server used by transport_test_peer and transport_bench: an RpcServer with echo, sleep,
// throw and stats handlers, run until SIGTERM/SIGINT.
#pragma once

#include <signal.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "asymov/transport/participant.h"
#include "asymov/transport/rpc_server.h"

namespace asymov::transport::testing {

struct PeerServerConfig {
  std::string id;
  std::string role;
  std::size_t threads = 2;
  std::uint32_t protocol_version = 0;
};

// Blocks SIGTERM/SIGINT (call before any thread starts) so that runPeerServer can sigwait for them.
inline void blockTerminationSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

inline Bytes toBytes(const std::string& s) { return Bytes(s.begin(), s.end()); }
inline std::string toString(const Bytes& b) { return std::string(b.begin(), b.end()); }

// Returns the process exit code.
inline int runPeerServer(const TransportOptions& options, const PeerServerConfig& config) {
  auto participant = ParticipantFactory::create(options, "peer-" + config.id);
  if (!participant.isOk()) {
    std::fprintf(stderr, "error: %s\n", participant.status().toString().c_str());
    return 2;
  }
  RpcServerOptions server_options;
  server_options.server_id = config.id;
  server_options.role = config.role;
  server_options.worker_threads = config.threads;
  server_options.protocol_version = config.protocol_version;
  auto server = RpcServer::create(*participant, server_options);
  if (!server.isOk()) {
    std::fprintf(stderr, "error: %s\n", server.status().toString().c_str());
    return 2;
  }
  RpcServer* raw = server->get();
  raw->registerHandler(
      "echo", [](const RequestContext&, const Bytes& payload) -> StatusOr<Bytes> { return payload; });
  // Sleeps `payload` milliseconds in small steps, stopping early on deadline or cancellation.
  raw->registerHandler("sleep", [](const RequestContext& context, const Bytes& payload) -> StatusOr<Bytes> {
    auto until = Clock::now() + std::chrono::milliseconds(std::stol(toString(payload)));
    while (Clock::now() < until) {
      if (context.deadline.cancelled()) return cancelled("sleep cancelled");
      if (context.deadline.expired()) return deadlineExceeded("sleep passed its deadline");
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return toBytes("slept");
  });
  // The same answer on the DDS thread that received the request (no pool hand-off).
  raw->registerHandler(
      "echo_inline", [](const RequestContext&, const Bytes& payload) -> StatusOr<Bytes> { return payload; },
      Dispatch::kInline);
  // Waits up to `payload` milliseconds until every reply written before is acknowledged.
  raw->registerHandler("acknowledged", [raw](const RequestContext&, const Bytes& payload) -> StatusOr<Bytes> {
    Status s = raw->waitForRepliesAcknowledged(
        Deadline::in(std::chrono::milliseconds(std::stol(toString(payload)))));
    if (!s.isOk()) return s;
    return toBytes("acknowledged");
  });
  raw->registerHandler("throw", [](const RequestContext&, const Bytes&) -> StatusOr<Bytes> {
    throw std::runtime_error("boom");
  });
  raw->registerHandler("stats", [raw](const RequestContext&, const Bytes&) -> StatusOr<Bytes> {
    auto s = raw->stats();
    return toBytes("requests=" + std::to_string(s.requests) +
                   " cancels=" + std::to_string(s.cancel_requests) + " refused=" + std::to_string(s.refused));
  });
  std::printf("READY %s\n", config.id.c_str());
  std::fflush(stdout);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  int sig = 0;
  sigwait(&set, &sig);
  std::printf("STOPPING %s\n", config.id.c_str());
  std::fflush(stdout);
  return 0;
}

}  // namespace asymov::transport::testing
