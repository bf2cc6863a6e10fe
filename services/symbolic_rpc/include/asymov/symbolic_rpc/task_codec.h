// Wire helpers of the task service (idl/task.idl): CDR encoding of the payload types into RPC
// Bytes and back, packed-state <-> word conversions, heuristic kind names, and the method names.
#pragma once

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "asymov/core/status.h"
#include "asymov/symbolic/state.h"
#include "asymov/transport/rpc_types.h"

namespace asymov::symbolic_rpc {

// RPC method names served by asymov-task-worker (role kTaskRole).
inline constexpr const char* kMethodLoad = "load";
inline constexpr const char* kMethodEvaluate = "evaluate";
inline constexpr const char* kMethodApplicable = "applicable";
inline constexpr const char* kMethodSuccessor = "successor";
inline constexpr const char* kMethodGoal = "goal";
inline constexpr const char* kMethodUnload = "unload";
inline constexpr const char* kTaskRole = "task";

enum class HeuristicKind { kFF, kAdd, kMax };
// "ff" | "add" | "max".
std::string_view heuristicKindName(HeuristicKind kind);
StatusOr<HeuristicKind> parseHeuristicKind(std::string_view text);

// CDR (with encapsulation header) of one generated IDL type.
template <typename T>
transport::Bytes encodeMessage(const T& message) {
  transport::Bytes out(T::getCdrSerializedSize(message) + 8);
  eprosima::fastcdr::FastBuffer buffer(reinterpret_cast<char*>(out.data()), out.size());
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
  cdr.serialize_encapsulation();
  message.serialize(cdr);
  out.resize(cdr.getSerializedDataLength());
  return out;
}

// Decodes `bytes` as a T; INVALID_ARGUMENT naming `what` when the bytes are truncated or garbage,
// FAILED_PRECONDITION when the message's protocol_version differs from this build's.
template <typename T>
StatusOr<T> decodeMessage(const transport::Bytes& bytes, std::string_view what) {
  T message;
  try {
    // FastBuffer wants a mutable pointer; the Cdr only reads from it here.
    eprosima::fastcdr::FastBuffer buffer(const_cast<char*>(reinterpret_cast<const char*>(bytes.data())),
                                         bytes.size());
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN, eprosima::fastcdr::Cdr::DDS_CDR);
    cdr.read_encapsulation();
    message.deserialize(cdr);
  } catch (const eprosima::fastcdr::exception::Exception& e) {
    return invalidArgument("malformed " + std::string(what) + " payload (" + std::to_string(bytes.size()) +
                           " bytes): " + e.what());
  } catch (const std::exception& e) {
    return invalidArgument("malformed " + std::string(what) + " payload: " + e.what());
  }
  if (message.protocol_version() != transport::protocolVersion()) {
    return failedPrecondition(std::string(what) + ": protocol version " +
                              std::to_string(message.protocol_version()) + ", this build speaks " +
                              std::to_string(transport::protocolVersion()));
  }
  return message;
}

// A state from `words` (which must be `words_per_state` long, with no bit set at or beyond
// `num_facts`); INVALID_ARGUMENT otherwise.
StatusOr<symbolic::State> stateFromWords(std::span<const std::uint64_t> words, std::size_t num_facts);
inline std::vector<std::uint64_t> wordsOf(const symbolic::State& s) { return s.words(); }

}  // namespace asymov::symbolic_rpc
