// RpcServer: serves requests addressed to one worker id (envelope.idl topics). Handlers are
// registered by method name and run on a worker thread pool (or, for handlers registered kInline,
// on the DDS callback thread: a hand-off less, for answers of microseconds that never block); an
// exception escaping a handler becomes an INTERNAL status. Requests from a peer with another
// protocol version are refused (FAILED_PRECONDITION and a log line). Replies finished close together
// are coalesced into one ReplyBatch per client. Optionally announces the worker's presence.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "asymov/core/status.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/rpc_types.h"

namespace asymov::transport {

struct RpcServerOptions {
  std::string server_id;  // worker id clients address (required)
  std::size_t worker_threads = 2;
  std::string role;                    // non-empty: announce presence with this role
  std::uint32_t capacity = 0;          // announced capacity; 0 = worker_threads
  std::uint32_t protocol_version = 0;  // 0 = protocolVersion(); other values only for tests
};

struct RpcServerStats {
  std::uint64_t requests = 0;
  std::uint64_t cancel_requests = 0;  // request ids named by Cancel messages that were still known
  std::uint64_t refused = 0;          // requests refused for a protocol version mismatch
};

// Where a handler runs. kPool: a worker thread (any handler). kInline: the DDS thread that received
// the request — about 20 us less per call on this project's machines (docs/transport.md), for
// handlers that answer in microseconds and never block (a status probe): while one runs, no other
// request, cancellation or match of this server is received.
enum class Dispatch { kPool, kInline };

class RpcServer {
 public:
  static StatusOr<std::unique_ptr<RpcServer>> create(std::shared_ptr<Participant> participant,
                                                     RpcServerOptions options);
  ~RpcServer();  // stops accepting, waits for running handlers
  RpcServer(const RpcServer&) = delete;
  RpcServer& operator=(const RpcServer&) = delete;

  // Registers (or replaces) the handler of `method`. Unknown methods get UNIMPLEMENTED.
  void registerHandler(const std::string& method, RpcHandler handler, Dispatch dispatch = Dispatch::kPool);
  // Waits until every reply written so far is acknowledged by the readers matched now (DDS
  // reliability: RpcWriter heartbeats every 10 ms, so the writer's history stays short). OK, or
  // DEADLINE_EXCEEDED naming the server.
  Status waitForRepliesAcknowledged(const Deadline& deadline) const;
  RpcServerStats stats() const;
  const std::string& serverId() const;

  struct Impl;

 private:
  explicit RpcServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace asymov::transport
