// CDR codec of service payloads: one generated IDL type <-> the Bytes carried by an RPC request or
// reply, with the protocol-version check every service needs. Shared by all DDS services.
#pragma once

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

#include <string>
#include <string_view>

#include "asymov/core/status.h"
#include "asymov/transport/rpc_types.h"

namespace asymov::transport {

// CDR (with encapsulation header) of one generated IDL type.
template <typename T>
Bytes encodeMessage(const T& message) {
  Bytes out(T::getCdrSerializedSize(message) + 8);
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
StatusOr<T> decodeMessage(const Bytes& bytes, std::string_view what) {
  T message;
  try {
    // FastBuffer wants a mutable pointer; the Cdr only reads from it here.
    eprosima::fastcdr::FastBuffer buffer(const_cast<char*>(reinterpret_cast<const char*>(bytes.data())),
                                         bytes.size());
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                               eprosima::fastcdr::Cdr::DDS_CDR);
    cdr.read_encapsulation();
    message.deserialize(cdr);
  } catch (const eprosima::fastcdr::exception::Exception& e) {
    return invalidArgument("malformed " + std::string(what) + " payload (" + std::to_string(bytes.size()) +
                           " bytes): " + e.what());
  } catch (const std::exception& e) {
    return invalidArgument("malformed " + std::string(what) + " payload: " + e.what());
  }
  if (message.protocol_version() != protocolVersion()) {
    return failedPrecondition(std::string(what) + ": protocol version " +
                              std::to_string(message.protocol_version()) + ", this build speaks " +
                              std::to_string(protocolVersion()));
  }
  return message;
}

}  // namespace asymov::transport
