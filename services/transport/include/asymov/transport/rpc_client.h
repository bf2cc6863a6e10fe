// RpcClient: asynchronous request/reply to one server worker over DDS (envelope.idl). call() returns
// a future; many small calls are batched into one RequestBatch sample (flushed when the batch is
// full, after flush_delay, or by flush()). Each call has a deadline (DEADLINE_EXCEEDED when it
// passes) and can be cancelled through the deadline's CancelToken (CANCELLED, and the server is told).
// When the server disappears (liveliness lease 1 s / participant lease 2 s) every pending call
// resolves to UNAVAILABLE; with ack_timeout, so does a call the server does not acknowledge in time.
#pragma once

#include <chrono>
#include <cstdint>
#include <future>
#include <memory>
#include <string>
#include <string_view>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"
#include "asymov/transport/participant.h"
#include "asymov/transport/rpc_types.h"

namespace asymov::transport {

struct RpcClientOptions {
  std::string server_id;  // worker id of the server to talk to (required)
  std::string client_id;  // empty = "<host>-<pid>-<n>"
  std::size_t max_batch_requests = 100;
  std::size_t max_batch_bytes = 64 * 1024;
  // How long a request may wait for others to join its batch; 0 = every call is sent at once.
  std::chrono::microseconds flush_delay{200};
  std::uint32_t protocol_version = 0;  // 0 = protocolVersion(); other values only for tests
  // > 0: every request asks the server to acknowledge it on arrival, and a call the server has not
  // acknowledged within this time resolves to UNAVAILABLE (and the server is told to cancel it). For
  // long calls whose request can be lost without any endpoint being lost: when both sides dropped
  // each other (a pause past the participant lease) the request may be written while the server's
  // side of the match is being rebuilt. 0 = no acknowledgements.
  std::chrono::milliseconds ack_timeout{0};
};

// Request-topic names for a server id (shared with RpcServer).
std::string rpcRequestTopic(const std::string& server_id);
std::string rpcReplyTopic(const std::string& server_id);
std::string rpcCancelTopic(const std::string& server_id);

struct RpcClientStats {
  std::uint64_t requests_sent = 0;
  std::uint64_t batches_sent = 0;    // RequestBatch samples written
  std::uint64_t unacknowledged = 0;  // calls resolved UNAVAILABLE for want of an acknowledgement
};

class RpcClient {
 public:
  static StatusOr<std::unique_ptr<RpcClient>> create(std::shared_ptr<Participant> participant,
                                                     RpcClientOptions options);
  ~RpcClient();  // pending calls resolve to CANCELLED
  RpcClient(const RpcClient&) = delete;
  RpcClient& operator=(const RpcClient&) = delete;

  // Waits until the server's request reader and reply writer are matched (and alive).
  Status waitForServer(const Deadline& deadline);
  bool serverAvailable() const;

  // Queues one request. The future never throws and always resolves, at the latest at `deadline`.
  std::future<RpcReply> call(std::string_view method, Bytes payload, Deadline deadline);
  // Sends the requests queued so far now.
  void flush();

  std::size_t pendingCount() const;
  RpcClientStats stats() const;
  const std::string& clientId() const;
  const std::string& serverId() const;

  struct Impl;

 private:
  explicit RpcClient(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace asymov::transport
