// Conversions between asymov::Status / Deadline and their wire forms.
#include "asymov/transport/rpc_types.h"

#include <asymov/idl/common.h>

#include <chrono>
#include <limits>

namespace asymov::transport {

std::uint32_t protocolVersion() { return common::PROTOCOL_VERSION; }

std::int64_t deadlineToWireNs(const Deadline& deadline) {
  if (deadline.at() == Clock::time_point::max()) return 0;
  auto left = deadline.at() - Clock::now();
  auto now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                    std::chrono::system_clock::now().time_since_epoch())
                    .count();
  auto wire = now_ns + std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
  return wire <= 0 ? 1 : wire;  // a deadline in the past stays a (passed) deadline, never "none"
}

Deadline deadlineFromWireNs(std::int64_t deadline_ns, CancelToken token) {
  if (deadline_ns == 0) return Deadline(Clock::time_point::max(), std::move(token));
  auto now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                    std::chrono::system_clock::now().time_since_epoch())
                    .count();
  // A hostile or garbled deadline must not overflow: far away = none, in the past = passed.
  if (deadline_ns <= now_ns) return Deadline(Clock::now(), std::move(token));
  const double left_s = static_cast<double>(deadline_ns - now_ns) * 1e-9;
  return Deadline::in(std::chrono::duration<double>(left_s), std::move(token));
}

common::Status statusToWire(const Status& status) {
  common::Status wire;
  wire.code(static_cast<std::int32_t>(status.code()));
  wire.message(status.message());
  wire.source(status.source());
  return wire;
}

Status statusFromWire(const common::Status& wire) {
  return Status(static_cast<StatusCode>(wire.code()), wire.message(), wire.source());
}

}  // namespace asymov::transport
