// Types shared by RpcClient and RpcServer: the reply a caller gets, what a handler sees, and the
// conversions between asymov::Status / Deadline and their wire forms (envelope.idl, common.idl).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "asymov/core/deadline.h"
#include "asymov/core/status.h"

namespace asymov::common {
class Status;
}

namespace asymov::transport {

// Protocol version this build speaks (common.idl PROTOCOL_VERSION).
std::uint32_t protocolVersion();

using Bytes = std::vector<std::uint8_t>;

// What RpcClient::call resolves to: the server's status and payload, or a local status
// (DEADLINE_EXCEEDED, CANCELLED, UNAVAILABLE when the server is lost, FAILED_PRECONDITION on a
// protocol mismatch).
struct RpcReply {
  std::uint64_t correlation_id = 0;
  Status status;
  Bytes payload;
};

// What a server handler sees besides the payload. `deadline` carries the caller's deadline and a
// token the server cancels when the caller sends a Cancel; long handlers should poll it.
struct RequestContext {
  std::string client_id;
  std::string method;
  std::uint64_t correlation_id = 0;
  Deadline deadline;
};

using RpcHandler = std::function<StatusOr<Bytes>(const RequestContext&, const Bytes& payload)>;

// Deadline <-> absolute system-clock nanoseconds (0 = no deadline).
std::int64_t deadlineToWireNs(const Deadline& deadline);
Deadline deadlineFromWireNs(std::int64_t deadline_ns, CancelToken token = {});

common::Status statusToWire(const Status& status);
Status statusFromWire(const common::Status& wire);

}  // namespace asymov::transport
